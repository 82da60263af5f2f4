"""The compile notice: said when numba compiles, never when it loads or merely is slow."""

from __future__ import annotations

import time

from numba import njit

from antsoccer.notice import CompileNotice


def test_compile_notice_only_when_numba_compiles(capsys):
    @njit
    def twice(x):
        return 2 * x

    with CompileNotice("compiling twice", after=0.0):
        twice(1)  # the first call compiles
        time.sleep(0.2)  # the timer's thread gets to print
    assert "compiling twice" in capsys.readouterr().err

    with CompileNotice("compiling again", after=0.0):
        twice(2)  # compiled already: nothing is compiled, however long the block takes
        time.sleep(0.2)
    assert capsys.readouterr().err == ""


def test_compile_notice_waits_for_its_delay(capsys):
    @njit
    def thrice(x):
        return 3 * x

    with CompileNotice("compiling thrice", after=60.0):
        thrice(1)
    assert capsys.readouterr().err == ""  # a compile quicker than the delay says nothing
