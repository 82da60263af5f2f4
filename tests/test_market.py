"""MarketTeam: registry, parameter files, the auction (consistency, ties, hysteresis, reset),
the role trace in recordings, and its strength over seeded games (``opponents.md`` 9)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.errors import ConfigError, FileFormatError
from antsoccer.match import Game
from antsoccer.sim.physics import physics_step
from antsoccer.teams import dispatch, market
from antsoccer.teams.market import params as MP
from antsoccer.teams.registry import get_team

L, W = 1.37, 0.7625


def cfg_of(length_s: float) -> MatchConfig:
    return MatchConfig(rules=RulesConfig(length_s=length_s))


# -- registry and parameter files ---------------------------------------------------------


def test_registered_with_alias():
    spec = get_team("MarketTeam")
    assert spec.name == "market" and spec.team_id == dispatch.MARKET == 7
    fmem, imem = spec.make_memory(MatchConfig(), 0, 1)
    assert fmem.shape == (market.F_SIZE,) and imem.shape == (market.I_SIZE,)
    np.testing.assert_array_equal(fmem[: MP.N_PARAMS], MP.default_params())


def test_parameter_table_is_consistent():
    assert len(MP.PARAMS) == MP.N_PARAMS == len(set(MP.NAMES))
    for i, name in enumerate(MP.NAMES):
        assert getattr(MP, name.upper()) == i  # slot constants follow the table
    assert np.all(MP.LOWER < MP.UPPER)


def test_default_file_is_a_ga_result_with_provenance():
    v, prov = MP.default_document()
    MP.check_vector(v)
    for key in ("command", "seed", "fitness", "package_version"):
        assert key in prov, key
    assert prov["command"].startswith("antsoccer tune market")


def test_roundtrip(tmp_path):
    v = MP.HAND_DEFAULTS.copy()
    v[MP.RHO] = 0.77
    path = MP.save(tmp_path / "p.json", v, {"command": "x", "seed": 1})
    w, prov = MP.load_with_provenance(path)
    np.testing.assert_array_equal(v, w)
    assert prov == {"command": "x", "seed": 1}


def _write(tmp_path, doc, name="p.json"):
    path = tmp_path / name
    path.write_text(json.dumps(doc))
    return path


def _good_doc():
    return {"format": MP.FORMAT, "version": MP.VERSION, "params": MP.to_dict(MP.HAND_DEFAULTS)}


def test_unknown_parameter_refused(tmp_path):
    doc = _good_doc()
    doc["params"]["mu7"] = 1.0
    with pytest.raises(ConfigError, match="unknown MarketTeam parameters: mu7"):
        MP.load(_write(tmp_path, doc))


def test_missing_parameter_refused(tmp_path):
    doc = _good_doc()
    del doc["params"]["rho"], doc["params"]["sup_b"]
    with pytest.raises(ConfigError, match="missing MarketTeam parameters: rho, sup_b"):
        MP.load(_write(tmp_path, doc))


def test_out_of_bounds_refused(tmp_path):
    doc = _good_doc()
    doc["params"]["kick_range"] = 9.0
    with pytest.raises(ConfigError, match=r"kick_range=9\.0 \(allowed 0\.3\.\.2\)"):
        MP.load(_write(tmp_path, doc))
    doc["params"]["kick_range"] = float("nan")
    with pytest.raises(ConfigError, match="kick_range"):
        MP.load(_write(tmp_path, doc))
    doc["params"]["kick_range"] = "far"
    with pytest.raises(ConfigError, match="must be numbers: kick_range"):
        MP.load(_write(tmp_path, doc))


def test_other_version_or_format_refused(tmp_path):
    doc = _good_doc()
    doc["version"] = 2
    with pytest.raises(FileFormatError, match="version 2 is not supported"):
        MP.load(_write(tmp_path, doc))
    doc = _good_doc()
    doc["format"] = "antsoccer-experience-table"
    with pytest.raises(FileFormatError, match="format"):
        MP.load(_write(tmp_path, doc))
    doc = _good_doc()
    doc["comment"] = "hi"
    with pytest.raises(FileFormatError, match="unknown keys: comment"):
        MP.load(_write(tmp_path, doc))
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(FileFormatError, match="not JSON"):
        MP.load(bad)
    with pytest.raises(FileFormatError, match="cannot read"):
        MP.load(tmp_path / "missing.json")


def test_params_file_from_the_environment(tmp_path, monkeypatch):
    v = MP.HAND_DEFAULTS.copy()
    v[MP.RHO] = 0.9
    path = MP.save(tmp_path / "mine.json", v)
    monkeypatch.setenv(market.PARAMS_ENV, str(path))
    fmem, _ = get_team("market").make_memory(MatchConfig(), 1, 0)
    assert fmem[MP.RHO] == 0.9
    monkeypatch.setenv(market.PARAMS_ENV, str(tmp_path / "missing.json"))
    with pytest.raises(FileFormatError):
        get_team("market").make_memory(MatchConfig(), 1, 0)


def test_memory_checks_its_vector():
    with pytest.raises(ConfigError, match="out of bounds"):
        market.memory(MP.UPPER + 1.0)
    with pytest.raises(ConfigError, match="at most 11"):
        market.memory(None, _FakeCfg(12), 0)  # (MatchConfig itself stops at 11)


class _FakeCfg:
    def __init__(self, n):
        self.west_size = self.east_size = n


# -- the auction, on views built by hand -------------------------------------------------


def _view(robots, ball, opps=(), heads=None, params=None):
    """fmem/imem with robot 0's view: team centres by local index (the last is the goalie)."""
    fmem, imem = market.memory(MP.HAND_DEFAULTS if params is None else params)
    market.reset_game(fmem, imem, len(robots))
    for j, (x, y) in enumerate(robots):
        fmem[market.F_TX + 2 * j] = x
        fmem[market.F_TX + 2 * j + 1] = y
        hx, hy = (1.0, 0.0) if heads is None else heads[j]
        fmem[market.F_OBS + market.O_HEAD + 2 * j] = hx
        fmem[market.F_OBS + market.O_HEAD + 2 * j + 1] = hy
    for j, (x, y) in enumerate(opps):
        fmem[market.F_OX + 2 * j] = x
        fmem[market.F_OX + 2 * j + 1] = y
    return fmem, imem, ball, len(opps)


def _run_auction(fmem, imem, ball, n_o, n=5):
    market.auction(fmem, imem, 0, n, n_o, ball[0], ball[1], L, W, 0.3, 2 * np.pi, 0.05)
    return market.allocation(imem, 0, n)


def _block(imem, key):
    return int(imem[market.I_OBS + key])


def test_roles_are_a_partition():
    fmem, imem, ball, n_o = _view([(-0.2, 0.1), (-0.8, 0.0), (0.3, 0.4), (0.2, -0.5),
                                   (-1.3, 0.0)], (0.0, 0.0), opps=[(0.5, 0.0), (0.1, 0.3)])
    roles = _run_auction(fmem, imem, ball, n_o)
    assert roles[4] == market.GOALIE  # player 0 (the 5th listed) is always the goalie
    assert sorted(roles[:4]) == [market.ATTACKER, market.DEFENDER, market.SECONDARY,
                                 market.SECONDARY]
    assert roles[0] == market.ATTACKER  # nearest to the point behind the ball
    assert roles[1] == market.DEFENDER  # nearest to D
    points = [int(imem[market.I_OBS + market.B_POINT + j]) for j in (2, 3)]
    assert points == [0, 1]  # robot 2 (north) takes the +n point, robot 3 the -n point


def test_ties_go_to_the_lower_player_number():
    # two field robots mirror images about the ball-goal line: identical bids
    for a, b in (((-0.5, 0.2), (-0.5, -0.2)), ((-0.5, -0.2), (-0.5, 0.2))):
        fmem, imem, ball, n_o = _view([a, b, (0.9, 0.6), (0.9, -0.6), (-1.3, 0.0)], (0.0, 0.0))
        roles = _run_auction(fmem, imem, ball, n_o)
        assert roles[0] == market.ATTACKER and roles[1] != market.ATTACKER
    # defenders: two robots equally far from D, the attacker elsewhere
    fmem, imem, ball, n_o = _view([(0.0, -0.1), (-0.7, 0.1), (-0.7, -0.1), (0.9, 0.6),
                                   (-1.3, 0.0)], (0.1, 0.0))
    roles = _run_auction(fmem, imem, ball, n_o)
    assert roles[:3] == [market.ATTACKER, market.DEFENDER, market.SECONDARY]


def test_hysteresis_keeps_the_current_attacker():
    p = MP.HAND_DEFAULTS.copy()
    p[MP.MU4] = 1.0  # seconds of bonus: 0.3 m at full speed
    robots = [(-0.30, 0.0), (-0.25, 0.0), (0.9, 0.6), (0.9, -0.6), (-1.3, 0.0)]
    fmem, imem, ball, n_o = _view(robots, (0.0, 0.0), params=p)
    assert _run_auction(fmem, imem, ball, n_o)[1] == market.ATTACKER  # nearer wins
    assert _block(imem, market.B_ATT) == 1
    fmem, imem, ball, n_o = _view(robots, (0.0, 0.0), params=p)
    imem[market.I_OBS + market.B_ATT] = 0  # robot 0 holds the role: 0.05 m is within mu4
    assert _run_auction(fmem, imem, ball, n_o)[0] == market.ATTACKER
    p[MP.MU4] = 0.0
    fmem, imem, ball, n_o = _view(robots, (0.0, 0.0), params=p)
    imem[market.I_OBS + market.B_ATT] = 0
    assert _run_auction(fmem, imem, ball, n_o)[1] == market.ATTACKER  # no bonus, no hold
    # the defender's bonus works alike
    p = MP.HAND_DEFAULTS.copy()
    p[MP.MU6] = 1.0
    robots = [(0.0, 0.0), (-0.85, 0.05), (-0.88, 0.0), (0.9, 0.6), (-1.3, 0.0)]
    fmem, imem, ball, n_o = _view(robots, (0.1, 0.0), params=p)
    assert _run_auction(fmem, imem, ball, n_o)[2] == market.DEFENDER  # 0.01 m from D
    fmem, imem, ball, n_o = _view(robots, (0.1, 0.0), params=p)
    imem[market.I_OBS + market.B_DEF] = 1  # robot 1 (0.054 m from D) holds the role
    assert _run_auction(fmem, imem, ball, n_o)[1] == market.DEFENDER


def test_a_stuck_attacker_lets_go():
    p = MP.HAND_DEFAULTS.copy()
    p[MP.MU4], p[MP.STUCK_TIME], p[MP.STUCK_PENALTY] = 1.0, 1.0, 3.0
    robots = [(-0.12, 0.0), (-0.6, 0.0), (0.9, 0.6), (0.9, -0.6), (-1.3, 0.0)]
    for still_ticks, attacker in ((19, 0), (20, 1)):  # 20 ticks = 1 s
        fmem, imem, ball, n_o = _view(robots, (0.0, 0.0), params=p)
        imem[market.I_OBS + market.B_ATT] = 0
        fmem[market.F_OBS + market.O_STILL + 0] = still_ticks
        assert _run_auction(fmem, imem, ball, n_o)[attacker] == market.ATTACKER


# -- the auction in games --------------------------------------------------------------------


def _stepped(west, east, seed, length_s, no_reuse=True, check=None):
    """Play a game tick by tick (MarketTeam recomputing every auction), calling check."""
    g = Game(west, east, seed, cfg_of(length_s))
    for side in (0, 1):
        if g.specs[side].name == "market":
            g.mems[side][1][market.I_MEMO_NO] = 1 if no_reuse else 0
    ids = [g.specs[s].team_id for s in (0, 1)]
    (wf, wi), (ef, ei) = g.mems
    while g.st.ints[0] < g.ph.n_ticks:
        dispatch.decide_team(ids[0], g.st, g.ph, 0, wf, wi, g.aux, g.mates, g.opps)
        dispatch.decide_team(ids[1], g.st, g.ph, 1, ef, ei, g.aux, g.mates, g.opps)
        if check is not None:
            check(g)
        physics_step(g.st, g.ph, g.spots)
    return g


@pytest.mark.parametrize("west,east", [("market", "aik"), ("schema", "market")])
def test_every_robot_reaches_the_same_allocation(west, east):
    side = 0 if west == "market" else 1
    n = 5
    seen = {"ticks": 0, "switches": 0, "last": None}

    def check(g):
        imem = g.mems[side][1]
        allocs = [market.allocation(imem, kl, n) for kl in range(n - 1)]  # field players
        assert all(a == allocs[0] for a in allocs), (int(g.st.ints[0]), allocs)
        roles = allocs[0]
        assert roles[n - 1] == market.GOALIE
        assert sorted(roles[: n - 1]) == [1, 2, 3, 3]
        first = 0 if side == 0 else g.ph.n_west
        assert [int(g.aux[first + j, 0]) for j in range(n)] == roles  # the role trace
        if g.st.ints[0] > 0:
            att = roles.index(market.ATTACKER)
            if seen["last"] is not None and att != seen["last"]:
                seen["switches"] += 1
            seen["last"] = att
            seen["ticks"] += 1

    g = _stepped(west, east, 11, 60.0, check=check)
    assert seen["ticks"] == g.ph.n_ticks - 1
    # hysteresis: the attacker changes, but not every few ticks
    assert 0 < seen["switches"] < seen["ticks"] / 10


def test_reusing_an_identical_auction_changes_nothing():
    a = _stepped("market", "brian", 5, 30.0, no_reuse=True)
    b = _stepped("market", "brian", 5, 30.0, no_reuse=False)
    np.testing.assert_array_equal(a.st.robots, b.st.robots)
    np.testing.assert_array_equal(a.st.ints, b.st.ints)
    assert a.mems[0][1][market.I_RECOMPUTED] > b.mems[0][1][market.I_RECOMPUTED]


def test_beliefs_reset_at_the_start_of_each_game():
    cfg = cfg_of(20.0)
    mem = market.memory(None, cfg, 0)
    r1 = Game("market", "brian", 3, cfg, memories=(mem, None)).run()
    assert mem[1][market.I_OBS + market.B_ATT] >= 0  # a belief after a game
    again = Game("market", "brian", 3, cfg, memories=(mem, None)).run()  # same memory
    fresh = Game("market", "brian", 3, cfg).run()
    assert (again.west_goals, again.east_goals) == (fresh.west_goals, fresh.east_goals)
    assert (r1.west_goals, r1.east_goals) == (fresh.west_goals, fresh.east_goals)
    # on a first tick every belief is cleared, whatever the memory held
    g = Game("market", "brian", 4, cfg, memories=(mem, None))
    dispatch.decide_team(dispatch.MARKET, g.st, g.ph, 0, mem[0], mem[1], g.aux, g.mates, g.opps)
    for kl in range(5):
        assert mem[1][market.I_OBS + kl * market.OBSI + market.B_ATT] == -1


def test_role_trace_in_recordings():
    result = Game("brian", "market", 2, cfg_of(30.0)).run(record=True)
    rec = result.recording
    # frame t shows the labels of tick t-1's decisions (frame 0 comes before any)
    roles = rec.aux[1:, 5:10, 0]  # East robots, listing order: players 1, 2, 3, 4, 0
    assert np.all(roles[:, 4] == market.GOALIE)
    for r in (market.ATTACKER, market.DEFENDER):
        assert np.all((roles[:, :4] == r).sum(axis=1) == 1)
    assert np.all((roles[:, :4] == market.SECONDARY).sum(axis=1) == 2)
    info = rec.team_info[1]
    assert info is not None and info["kind"] == "market" and len(info["roles"]) == 4


def test_mirror_and_other_team_sizes_run():
    for n in (1, 2, 3, 4, 7, 11):
        cfg = cfg_of(10.0).with_(west_size=n, east_size=n)
        Game("market", "aik", 1, cfg).run()
    r = Game("market", "market", 1, cfg_of(30.0)).run()
    assert r.west_goals >= 0


# -- strength (statistical, seeded) ---------------------------------------------------------


def _panel(opponent, seeds, length_s):
    """(mine, theirs) of MarketTeam against opponent: every seed once on each side."""
    cfg = cfg_of(length_s)
    out = []
    for seed in seeds:
        r = Game("market", opponent, seed, cfg).run()
        out.append((r.west_goals, r.east_goals))
        r = Game(opponent, "market", seed, cfg).run()
        out.append((r.east_goals, r.west_goals))
    return np.array(out)


SEEDS_600 = range(20)  # 40 games: 20 seeds, each on both sides (tuning used other seeds)


def test_beats_brian_in_600s_games():
    g = _panel("brian", SEEDS_600, 600.0)
    assert len(g) == 40
    assert (g[:, 0] > g[:, 1]).mean() >= 0.95, g.tolist()


def test_beats_schema_in_600s_games():
    g = _panel("schema", SEEDS_600, 600.0)
    assert (g[:, 0] > g[:, 1]).mean() >= 0.75, g.tolist()


def test_outscores_aik_in_600s_games():
    g = _panel("aik", SEEDS_600, 600.0)
    assert (g[:, 0] - g[:, 1]).mean() > 0.0, g.tolist()


def test_beats_brian_in_2_minute_games():
    g = _panel("brian", range(20), 120.0)
    assert (g[:, 0] > g[:, 1]).mean() >= 0.90, g.tolist()
