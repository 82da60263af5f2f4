"""``antsoccer tune market``: a tiny GA end to end, checkpoints and their resumption."""

from __future__ import annotations

import builtins
import json
import shlex

import numpy as np
import pytest

from antsoccer.cli import main
from antsoccer.errors import ConfigError
from antsoccer.experiments import ga
from antsoccer.teams.market import params as MP

pytest.importorskip("deap")

TINY = ["tune", "market", "--against", "brian,gotoball", "--games", "1", "--population", "4",
        "--generations", "3", "--seed", "3", "--length", "8", "--workers", "1"]


def _run(args, tmp_path, name):
    out = tmp_path / f"{name}.json"
    ck = tmp_path / f"{name}.ckpt.json"
    code = main([*args, "--out", str(out), "--checkpoint", str(ck)])
    return code, out, ck


def test_tiny_run_end_to_end(tmp_path, capsys):
    code, out, ck = _run(TINY, tmp_path, "a")
    assert code == 0
    v, prov = MP.load_with_provenance(out)
    assert prov["command"] == ("antsoccer tune market --against brian,gotoball --games 1 "
                               "--population 4 --generations 3 --seed 3 --length 8")
    assert prov["seed"] == 3 and prov["package_version"]
    assert isinstance(prov["fitness"], float)
    doc = json.loads(ck.read_text())
    assert doc["format"] == ga.CHECKPOINT_FORMAT and doc["generation"] == 3
    assert len(doc["history"]) == 4 and len(doc["population"]) == 4
    # the best of the run is the best fitness any generation reported
    assert prov["fitness"] == max(h["best"] for h in doc["history"])
    # and that fitness is what the written vector plays
    seeds = ga.TuneConfig(against=("brian", "gotoball"), games=1, population=4,
                          generations=3, seed=3, length_s=8.0, elite=2).game_seeds()
    assert ga.fitness_of(v, ["brian", "gotoball"], seeds, 8.0) == prov["fitness"]
    assert "best fitness" in capsys.readouterr().out


def test_resume_after_an_interruption_gives_the_same_result(tmp_path, monkeypatch):
    code, ref_out, _ = _run(TINY, tmp_path, "ref")
    assert code == 0
    real_run = ga.run
    generations_seen = []

    def interrupted(cfg, **kw):
        inner = kw["on_generation"]

        def on_generation(entry):
            inner(entry)
            generations_seen.append(entry["generation"])
            if entry["generation"] == 1:
                raise KeyboardInterrupt  # as if stopped right after generation 1's checkpoint

        kw["on_generation"] = on_generation
        return real_run(cfg, **kw)

    monkeypatch.setattr(ga, "run", interrupted)
    code, out, ck = _run(TINY, tmp_path, "cut")
    assert code == 130 and generations_seen == [0, 1]
    assert not out.exists() and json.loads(ck.read_text())["generation"] == 1
    monkeypatch.setattr(ga, "run", real_run)
    code, out, ck = _run(TINY, tmp_path, "cut")  # the same command again: resumes
    assert code == 0
    a = json.loads(ref_out.read_text())
    b = json.loads(out.read_text())
    assert a == b  # same vector, same fitness, same provenance
    assert json.loads(ck.read_text())["generation"] == 3


def test_parallel_workers_give_the_same_result(tmp_path):
    args = [*TINY[:-1], "2"]
    assert args[-2:] == ["--workers", "2"]
    code, par, _ = _run(args, tmp_path, "par")
    assert code == 0
    code, ser, _ = _run(TINY, tmp_path, "ser")
    assert code == 0
    assert json.loads(par.read_text()) == json.loads(ser.read_text())


def test_checkpoint_of_another_run_is_refused(tmp_path, capsys):
    code, out, ck = _run(TINY, tmp_path, "a")
    assert code == 0
    other = [a if a != "3" else "4" for a in TINY]  # --seed 4 (and --generations 4)
    code = main([*other, "--out", str(tmp_path / "b.json"), "--checkpoint", str(ck)])
    assert code == 2
    err = capsys.readouterr().err
    assert "another run" in err and "seed" in err and "generations" in err


def test_user_errors(tmp_path, capsys):
    assert main(["tune", "brian", "--out", str(tmp_path / "x.json")]) == 2
    assert "only MarketTeam" in capsys.readouterr().err
    assert main([*TINY[:3], "nosuchteam", *TINY[4:], "--out", str(tmp_path / "x.json")]) == 2
    assert "unknown team" in capsys.readouterr().err
    bad = tmp_path / "bad.ckpt.json"
    bad.write_text("{}")
    assert main([*TINY, "--out", str(tmp_path / "x.json"), "--checkpoint", str(bad)]) == 2
    assert "not an antsoccer-ga-checkpoint" in capsys.readouterr().err


def test_missing_deap_names_the_pip_command(monkeypatch):
    real_import = builtins.__import__

    def no_deap(name, *args, **kw):
        if name == "deap" or name.startswith("deap."):
            raise ImportError("No module named 'deap'")
        return real_import(name, *args, **kw)

    monkeypatch.setattr(builtins, "__import__", no_deap)
    with pytest.raises(ConfigError, match=r'pip install "antsoccer\[tune\]"'):
        ga.require_deap()


def test_genes_map_onto_the_bounds():
    g = ga.to_genes(MP.HAND_DEFAULTS)
    np.testing.assert_allclose(ga.to_params(g), MP.HAND_DEFAULTS, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(ga.to_params([0.0] * MP.N_PARAMS), MP.LOWER)
    np.testing.assert_allclose(ga.to_params([1.0] * MP.N_PARAMS), MP.UPPER, rtol=1e-15)
    MP.check_vector(ga.to_params([1.0] * MP.N_PARAMS))  # always inside the bounds
    MP.check_vector(ga.to_params([-0.5 if i % 2 else 1.5 for i in range(MP.N_PARAMS)]))


@pytest.mark.slow
def test_the_recorded_run_writes_the_packaged_defaults(tmp_path):
    """The GA run named in the package's market_default.json, run again, writes that file's
    parameters and provenance: MarketTeam's games, and the GA, are what they were (about two
    minutes on two cores)."""
    v, prov = MP.default_document()
    args = shlex.split(prov["command"])
    assert args[:3] == ["antsoccer", "tune", "market"]
    out = tmp_path / "p.json"
    assert main([*args[1:], "--out", str(out), "--checkpoint", str(tmp_path / "c.json")]) == 0
    w, again = MP.load_with_provenance(out)
    np.testing.assert_array_equal(w, v)
    again.pop("package_version")
    prov.pop("package_version")
    assert again == prov
