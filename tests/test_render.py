"""`antsoccer render`: PNG, GIF and MP4 of recordings, the overlays (checked by their
pixels), the optional recording fields, and one-line refusals of bad input."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from PIL import Image

from antsoccer.cli import main
from antsoccer.recording import Recording
from antsoccer.viewer import labels as LB
from antsoccer.viewer.draw import VECTOR_COLOUR, FieldPainter
from antsoccer.viewer.sample import synthetic_recording


@pytest.fixture(scope="module")
def rec():
    return synthetic_recording(seconds=6.0)


@pytest.fixture(scope="module")
def rec_file(rec, tmp_path_factory):
    return rec.save(tmp_path_factory.mktemp("rec") / "syn.npz")


def near(img: Image.Image, colour, tol: int = 12) -> np.ndarray:
    a = np.asarray(img.convert("RGB")).astype(int)
    return np.all(np.abs(a - np.array(colour)) <= tol, axis=-1)


def window(mask: np.ndarray, cx: float, cy: float, r: float) -> np.ndarray:
    y0, y1 = int(max(0, cy - r)), int(cy + r + 1)
    x0, x1 = int(max(0, cx - r)), int(cx + r + 1)
    return mask[y0:y1, x0:x1]


def one_line_error(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    return err


# -- formats -------------------------------------------------------------------------------


def test_png_and_gif(rec_file, tmp_path, capsys):
    png, gif = tmp_path / "a.png", tmp_path / "a.gif"
    assert main(["render", str(rec_file), "--out", str(png), "--to", "3"]) == 0
    assert main(["render", str(rec_file), "--out", str(gif), "--from", "1", "--to", "3",
                 "--overlays", "all"]) == 0
    img = Image.open(png)
    assert img.size[0] == 640
    assert near(img, (34, 120, 52)).mean() > 0.3  # mostly grass
    assert near(img, LB_WEST).sum() > 50 and near(img, LB_EAST).sum() > 50
    g = Image.open(gif)
    assert g.n_frames == 21  # 2 s at 10 fps
    assert g.size[0] == img.size[0] and g.size[1] >= img.size[1]  # a longer colour key


LB_WEST, LB_EAST = (40, 110, 230), (235, 190, 30)


def test_mp4(rec_file, tmp_path):
    ffmpeg = pytest.importorskip("imageio_ffmpeg", reason="imageio-ffmpeg (the `video` extra) "
                                 "is not installed")
    out = tmp_path / "a.mp4"
    assert main(["render", str(rec_file), "--out", str(out), "--from", "0", "--to", "2",
                 "--overlays", "grid,vectors"]) == 0
    reader = ffmpeg.read_frames(str(out))
    meta = reader.__next__()
    frames = list(reader)
    assert len(frames) == 41  # 2 s at 20 fps: real time
    w, h = meta["size"]
    assert w % 2 == 0 and h % 2 == 0 and w == 640
    first = np.frombuffer(frames[0], np.uint8).reshape(h, w, 3)
    assert near(Image.fromarray(first), (34, 120, 52), tol=20).mean() > 0.25


def test_mp4_without_imageio_ffmpeg_names_the_pip_command(rec_file, tmp_path, capsys,
                                                          monkeypatch):
    import builtins

    real = builtins.__import__

    def fake(name, *a, **k):
        if name == "imageio_ffmpeg":
            raise ImportError("no module")
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", fake)
    err = one_line_error(capsys, ["render", str(rec_file), "--out", str(tmp_path / "x.mp4")])
    assert "pip install" in err and "video" in err
    assert not (tmp_path / "x.mp4").exists()


# -- overlays --------------------------------------------------------------------------------


def test_overlays_are_drawn(rec):
    p = FieldPainter(rec, 800)
    t = 70
    plain = p.frame(t)
    rr = p.R * p.scale
    # grid: the ball's cell is shaded, its pixels change; elsewhere the grid lines appear
    grid = p.frame(t, overlays=["grid"])
    rows, cols = p.grid
    r, c = LB.cell_of(*(float(v) for v in rec.ball[t]), p.L, p.W, rows, cols)
    cx, cy = p.px(-p.L + 2 * p.L * (c + 0.5) / cols, -p.W + 2 * p.W * (r + 0.5) / rows)
    a, b = np.asarray(plain).astype(int), np.asarray(grid).astype(int)
    changed = np.any(a != b, axis=-1)
    assert window(changed, cx, cy + 20, 15).mean() > 0.5
    # actions: a ring in the action's colour round each learning robot
    acts = p.frame(t, overlays=["actions"])
    for k in range(rec.n_west):
        colour = LB.ACTION_COLOURS[int(rec.aux[t, k, 0])]
        x, y = p.px(*(float(v) for v in rec.robots[t, k, :2]))
        assert window(near(acts, colour, 30), x, y, rr + 5).sum() > 10, k
        assert window(near(plain, colour, 30), x, y, rr + 5).sum() < \
            window(near(acts, colour, 30), x, y, rr + 5).sum()
    # roles: MarketTeam's robots get their role's ring
    roles = p.frame(t, overlays=["roles"])
    for k in range(rec.n_west, rec.n_robots):
        colour = LB.ROLE_COLOURS[int(rec.aux[t, k, 0])]
        x, y = p.px(*(float(v) for v in rec.robots[t, k, :2]))
        assert window(near(roles, colour, 30), x, y, rr + 5).sum() > 10, k
    # vectors: arrows in their own colour, only with the overlay
    vec = p.frame(t, overlays=["vectors"])
    assert near(plain, VECTOR_COLOUR, 20).sum() == 0
    assert near(vec, VECTOR_COLOUR, 20).sum() > 200
    k = 0
    h, v = (float(x) for x in rec.commands[t, k])
    x, y = rec.robots[t, k, :2]
    tip = p.px(float(x) + 0.2 * v * math.cos(h), float(y) + 0.2 * v * math.sin(h))
    assert window(near(vec, VECTOR_COLOUR, 20), *tip, 4).sum() > 0


def test_old_recordings_without_extras_still_render(rec, tmp_path):
    bare = Recording(dict(rec.meta), rec.robots, rec.ball, rec.score, rec.aux)
    bare.meta.pop("team_info")
    bare.meta.pop("table_side")
    back = Recording.load(bare.save(tmp_path / "old.npz"))
    assert back.commands is None and back.table is None
    img = FieldPainter(back, 400).frame(10, overlays=("grid", "actions", "vectors", "roles"))
    assert img.size[0] == 400  # labels fall back on the team names; no vectors to draw


def test_optional_fields_round_trip(rec, tmp_path):
    back = Recording.load(rec.save(tmp_path / "r.npz"))
    assert back.meta == json.loads(json.dumps(rec.meta))
    assert np.array_equal(back.commands, rec.commands) and back.commands.dtype == np.float32
    assert np.array_equal(back.table, rec.table) and back.meta["table_side"] == 0
    assert back.team_info[0]["kind"] == "braitenberg" and back.team_info[1]["kind"] == "market"
    with pytest.raises(ValueError):
        rec.add_table(np.zeros((3, 81, 5)), 0)
    with pytest.raises(ValueError):
        rec.add_commands(np.zeros((rec.n_ticks, 2, 2)))


def test_recorded_games_carry_commands_and_team_info():
    from antsoccer.config import MatchConfig, RulesConfig
    from antsoccer.match import play_game

    res = play_game("gotoball", "null", 2, MatchConfig(rules=RulesConfig(length_s=3)),
                    record=True)
    r = res.recording
    assert r.commands.shape == (r.n_ticks, 10, 2)
    assert np.all(r.commands[:, :5, 1] > 0)  # GoToBall drives
    # a robot turns towards its commanded heading: after a tick it points closer to it
    k, t = 0, 5
    want = float(r.commands[t, k, 0])
    before = abs(math.remainder(float(r.robots[t, k, 2]) - want, 2 * math.pi))
    after = abs(math.remainder(float(r.robots[t + 1, k, 2]) - want, 2 * math.pi))
    assert after <= before + 1e-6
    assert r.team_info == [None, None]


# -- bad input -------------------------------------------------------------------------------


def test_bad_files_get_one_line(rec_file, tmp_path, capsys):
    out = str(tmp_path / "x.png")
    err = one_line_error(capsys, ["render", str(tmp_path / "missing.npz"), "--out", out])
    assert "no such file" in err
    data = rec_file.read_bytes()
    (tmp_path / "cut.npz").write_bytes(data[: len(data) // 3])
    one_line_error(capsys, ["render", str(tmp_path / "cut.npz"), "--out", out])
    np.savez(tmp_path / "foreign.npz", a=np.zeros(3))
    err = one_line_error(capsys, ["render", str(tmp_path / "foreign.npz"), "--out", out])
    assert "not an antsoccer recording" in err
    (tmp_path / "text.npz").write_text("hello")
    one_line_error(capsys, ["render", str(tmp_path / "text.npz"), "--out", out])
    np.save(tmp_path / "plain.npy", np.zeros(3))
    one_line_error(capsys, ["render", str(tmp_path / "plain.npy"), "--out", out])
    one_line_error(capsys, ["render", str(tmp_path), "--out", out])
    # a recording whose optional array has the wrong shape
    r = Recording.load(rec_file)
    r.commands = r.commands[:, :3]
    r.save(tmp_path / "badcmd.npz")
    err = one_line_error(capsys, ["render", str(tmp_path / "badcmd.npz"), "--out", out])
    assert "commands" in err
    # meta without the field description
    r = Recording.load(rec_file)
    del r.meta["config"]["field"]
    r.save(tmp_path / "badmeta.npz")
    one_line_error(capsys, ["render", str(tmp_path / "badmeta.npz"), "--out", out])
    assert not (tmp_path / "x.png").exists()


def test_bad_options_get_one_line(rec_file, tmp_path, capsys):
    err = one_line_error(capsys, ["render", str(rec_file), "--out", str(tmp_path / "x.png"),
                                  "--overlays", "grid,heat"])
    assert "unknown overlay 'heat'" in err
    err = one_line_error(capsys, ["render", str(rec_file), "--out", str(tmp_path / "x.bmp")])
    assert ".mp4" in err
    one_line_error(capsys, ["render", str(rec_file), "--out", str(tmp_path / "x.png"),
                            "--from", "5", "--to", "2"])
