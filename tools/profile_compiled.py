"""Which compiled function a part of a tick spends its time in (Linux ``perf``, sampling).

``antsoccer bench --breakdown`` says how long the physics and each team's decision take;
this says where inside them.  It records one game between built-in teams (as the
breakdown does), writes a perf map (``/tmp/perf-PID.map``: address, size and name of
every function numba compiled in this process, which is how perf names code that was
compiled at run time), then replays one part over the recorded ticks again and again while
``perf record -e cpu-clock`` samples this process, and prints the share of samples per
function, names demangled to ``module.function``::

    python tools/profile_compiled.py market schema --part west --seconds 10

Parts: ``west`` / ``east`` (that team's decisions), ``physics``, ``game`` (the whole
loop).  numba's cached code holds no function names, so the kernels are compiled afresh
into a private cache (about a minute).  Functions that LLVM inlined into their callers
count as their callers.  ``--annotate module.function`` also disassembles that function
from this process's memory (``objdump``) and prints its hottest instructions with the few
before each: where a kernel spends its own time (e.g. stores of a call's arguments).
Needs ``perf`` (Debian package ``linux-perf``) and permission to sample one's own
processes (``kernel.perf_event_paranoid`` <= 2, the usual default).
"""

from __future__ import annotations

import argparse
import gc
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter


def compiled_functions() -> list[tuple[int, str]]:
    """(address, symbol) of every function defined in the code numba compiled so far."""
    from numba.core.dispatcher import Dispatcher

    found = set()
    for obj in gc.get_objects():
        if not isinstance(obj, Dispatcher):
            continue
        for cres in obj.overloads.values():
            lib = cres.library
            module = getattr(lib, "_final_module", None)
            if module is None:
                continue
            for fn in module.functions:
                if fn.is_declaration:
                    continue
                addr = lib.get_pointer_to_function(fn.name)
                if addr:
                    found.add((addr, fn.name))
    return sorted(found)


def write_perf_map(functions: list[tuple[int, str]]) -> str:
    """The perf map of this process (each function's size: up to the next one)."""
    path = f"/tmp/perf-{os.getpid()}.map"
    with open(path, "w") as fh:
        for i, (addr, name) in enumerate(functions):
            end = functions[i + 1][0] if i + 1 < len(functions) else addr + 4096
            fh.write(f"{addr:x} {min(end - addr, 1 << 20):x} {name}\n")
    return path


def short_name(symbol: str) -> str:
    """numba's mangled ``_ZN9antsoccer5teams6market6decideB4v284...`` ->
    ``antsoccer.teams.market.decide``; other symbols unchanged."""
    if not symbol.startswith("_ZN"):
        return symbol
    parts, i = [], 3
    while i < len(symbol) and symbol[i].isdigit():
        m = re.match(r"\d+", symbol[i:])
        n = int(m.group())
        i += len(m.group())
        parts.append(symbol[i:i + n])
        i += n
        if i < len(symbol) and symbol[i] == "B":  # numba's ABI tag: the name ends here
            break
    return ".".join(parts) if parts else symbol


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("west")
    ap.add_argument("east")
    ap.add_argument("--part", choices=("west", "east", "physics", "game"), default="west")
    ap.add_argument("--seconds", type=float, default=10.0, help="wall seconds sampled")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--top", type=int, default=20)
    ap.add_argument("--annotate", metavar="NAME",
                    help="also print the hottest instructions of the function of this "
                         "name (e.g. antsoccer.teams.market.decide), disassembled")
    args = ap.parse_args(argv)
    if shutil.which("perf") is None:
        raise SystemExit("perf is not installed (Debian: apt install linux-perf)")
    if "numba" in sys.modules:
        raise SystemExit("run profile_compiled.py as a script: numba must not be imported yet")
    cache = tempfile.mkdtemp(prefix="antsoccer-profile-")
    os.environ["NUMBA_CACHE_DIR"] = cache  # read by numba when antsoccer imports it
    try:
        return _profile(args)
    finally:
        shutil.rmtree(cache, ignore_errors=True)


def _profile(args) -> int:
    from antsoccer import breakdown

    print("compiling (a private numba cache: about a minute) ...", file=sys.stderr)
    tape = breakdown.record(args.west, args.east, args.seed)
    part = {
        "west": lambda: breakdown.run_decisions(tape, 0),
        "east": lambda: breakdown.run_decisions(tape, 1),
        "physics": lambda: breakdown.run_physics(tape),
        "game": lambda: breakdown.run_game(tape),
    }[args.part]
    part()  # compiled before the map is written
    functions = compiled_functions()
    perf_map = write_perf_map(functions)
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "perf.data")
        rec = subprocess.Popen(["perf", "record", "-q", "-e", "cpu-clock", "-F", "4000",
                                "-p", str(os.getpid()), "-o", data],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        time.sleep(0.5)  # perf attaches
        start = time.perf_counter()
        while time.perf_counter() - start < args.seconds:
            part()
        rec.send_signal(signal.SIGINT)
        _, err = rec.communicate()
        if rec.returncode not in (0, -2):
            raise SystemExit(f"perf record failed: {err.decode().strip()}")
        report = subprocess.run(["perf", "report", "-i", data, "--sort", "sym", "--stdio",
                                 "-q", "--percent-limit", "0.2"],
                                capture_output=True, text=True, check=True).stdout
        ips = None
        if args.annotate:
            ips = subprocess.run(["perf", "script", "-i", data, "-F", "ip"],
                                 capture_output=True, text=True, check=True).stdout.split()
    os.remove(perf_map)
    shares: Counter = Counter()
    for line in report.splitlines():
        m = re.match(r"\s*([\d.]+)%\s+\[.\]\s+(\S+)", line)
        if m:
            shares[short_name(m.group(2))] += float(m.group(1))
    print(f"{args.west} v {args.east}, {args.part}: share of samples by function")
    for name, pct in shares.most_common(args.top):
        print(f"{pct:6.1f} %  {name}")
    if ips is not None:
        annotate(functions, [int(ip, 16) for ip in ips], args.annotate)
    return 0


def annotate(functions: list[tuple[int, str]], ips: list[int], name: str,
             lines: int = 40) -> None:
    """Print the `lines` hottest instructions of the function called `name` (by
    :func:`short_name`), from its machine code in this process, with their share of the
    function's samples and the names of the functions its calls go to."""
    import ctypes

    spans = [(a, functions[i + 1][0] if i + 1 < len(functions) else a + 4096, s)
             for i, (a, s) in enumerate(functions)]
    mine = [(a, b) for a, b, s in spans if short_name(s) == name]
    if not mine:
        raise SystemExit(f"no compiled function is called {name}")
    start, end = max(mine, key=lambda ab: sum(ab[0] <= ip < ab[1] for ip in ips))
    hits = Counter(ip for ip in ips if start <= ip < end)
    with tempfile.NamedTemporaryFile(suffix=".bin") as fh:
        fh.write(ctypes.string_at(start, end - start))
        fh.flush()
        asm = subprocess.run(["objdump", "-D", "-b", "binary", "-m", "i386:x86-64",
                              f"--adjust-vma={start:#x}", "--no-show-raw-insn", fh.name],
                             capture_output=True, text=True, check=True).stdout
    names = {a: short_name(s) for a, s in functions}
    total = max(1, sum(hits.values()))
    rows = []
    for line in asm.splitlines():
        m = re.match(r"\s*([0-9a-f]+):\s+(.*)", line)
        if not m:
            continue
        addr, text = int(m.group(1), 16), m.group(2)
        call = re.search(r"call\s+0x([0-9a-f]+)", text)
        if call and int(call.group(1), 16) in names:
            text += f"   <{names[int(call.group(1), 16)]}>"
        rows.append((addr, text))
    # the hottest instructions in address order, each after the few before it (a sample
    # often lands just after the instruction that stalled)
    hot = sorted(range(len(rows)), key=lambda i: -hits[rows[i][0]])[:lines]
    shown = sorted({j for i in hot for j in range(max(0, i - 3), i + 1)})
    print(f"\n{name}: {total} samples, {len(rows)} instructions; the {lines} hottest, with "
          f"the three before each (offset, share of the function's samples, instruction):")
    last = None
    for i in shown:
        if last is not None and i != last + 1:
            print("  ...")
        addr, text = rows[i]
        print(f"  +{addr - start:05x} {100 * hits[addr] / total:5.1f} %  {text}")
        last = i


if __name__ == "__main__":
    raise SystemExit(main())
