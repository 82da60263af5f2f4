"""The viewer's web server without a browser: loopback only, nothing but its own files,
a live stream that survives clients vanishing, malformed requests answered (never fatal),
and the `view` / `watch` commands' one-line refusals."""

from __future__ import annotations

import base64
import http.client
import json
import socket
import struct
import threading
import time

import numpy as np
import pytest

from antsoccer.cli import main
from antsoccer.learning.config import LearnerConfig
from antsoccer.recording import Recording
from antsoccer.viewer.sample import synthetic_recording
from antsoccer.viewer.server import (
    LiveApp,
    ViewApp,
    make_server,
    serve_in_thread,
    shutdown,
)


class FakeGame:
    """A LiveGame stand-in that replays a synthetic recording (no physics to compile)."""

    def __init__(self, seconds=20.0):
        self.rec = synthetic_recording(seconds=seconds)
        self.n_ticks, self.n, self.dt = self.rec.n_ticks, self.rec.n_robots, self.rec.dt
        self.cfg = None
        self.table_side = 0
        self.tick = 0

    @property
    def over(self):
        return self.tick >= self.n_ticks

    def meta(self):
        return dict(self.rec.meta, goals=[])

    def probabilities(self):
        return self.rec.table[0]

    def step(self):
        t = self.tick
        if t >= self.n_ticks:
            return None
        self.tick += 1
        r = self.rec
        prev = r.table[t - 1] if t else r.table[0]
        return {"t": t, "robots": r.robots[t], "ball": r.ball[t], "score": r.score[t],
                "aux": r.aux[t], "commands": r.commands[t], "table": r.table[t],
                "changed": np.flatnonzero(r.table[t].ravel() != prev.ravel())}


@pytest.fixture(scope="module")
def rec_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("runs")
    synthetic_recording(seconds=4, seed=1).save(d / "a.npz")
    (d / "sub").mkdir()
    synthetic_recording(seconds=3, table=False, seed=2).save(d / "sub" / "b.npz")
    np.savez(d / "foreign.npz", x=np.zeros(2))
    (d / "notes.txt").write_text("not a recording")
    return d


@pytest.fixture(scope="module")
def view_server(rec_dir):
    server = make_server(ViewApp(rec_dir))
    serve_in_thread(server)
    yield server
    shutdown(server)


@pytest.fixture()
def live_server():
    app = LiveApp(FakeGame, title="fake", speed=8.0, playing=True)
    server = make_server(app)
    serve_in_thread(server)
    yield server
    shutdown(server)


def get(server, path, method="GET", body=None, headers=None):
    c = http.client.HTTPConnection("127.0.0.1", server.server_address[1], timeout=10)
    c.request(method, path, body=body, headers=headers or {})
    r = c.getresponse()
    data = r.read()
    c.close()
    return r.status, r.headers, data


def raw(server, data: bytes, read=True, timeout=5.0) -> bytes:
    s = socket.create_connection(("127.0.0.1", server.server_address[1]), timeout=timeout)
    try:
        s.sendall(data)
        if not read:
            return b""
        s.shutdown(socket.SHUT_WR)  # the request is complete: the server sees its end
        chunks = []
        while True:
            try:
                chunk = s.recv(65536)
            except (TimeoutError, ConnectionResetError):
                break
            if not chunk:
                break
            chunks.append(chunk)
        return b"".join(chunks)
    finally:
        s.close()


def status_of(reply: bytes) -> int:
    return int(reply.split(b" ", 2)[1]) if reply.startswith(b"HTTP/") else -1


def alive(server) -> bool:
    status, _, body = get(server, "/api/session")
    return status == 200 and b'"mode"' in body


# -- binding ---------------------------------------------------------------------------


def _non_loopback_address():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        s.connect(("10.255.255.255", 1))  # no packet is sent: this only picks an interface
        ip = s.getsockname()[0]
    except OSError:
        return None
    finally:
        s.close()
    return None if ip.startswith("127.") else ip


def test_binds_to_loopback_only_and_a_free_port(view_server):
    host, port = view_server.server_address[:2]
    assert host == "127.0.0.1" and port > 0
    assert view_server.url == f"http://127.0.0.1:{port}/"
    other = _non_loopback_address()
    if other is not None:
        with pytest.raises(OSError):
            socket.create_connection((other, port), timeout=2).close()
    second = make_server(view_server.RequestHandlerClass.app)  # port 0: another free port
    try:
        assert second.server_address[1] != port
    finally:
        second.server_close()


def test_port_in_use_is_a_one_line_error(view_server, capsys, rec_dir):
    port = view_server.server_address[1]
    assert main(["view", str(rec_dir / "a.npz"), "--port", str(port)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "cannot listen" in err


# -- what is served ----------------------------------------------------------------------


def test_page_static_files_and_recordings(view_server, rec_dir):
    status, headers, body = get(view_server, "/")
    assert status == 200 and b"/static/app.js" in body
    assert "script-src 'self'" in headers["Content-Security-Policy"]
    status, headers, body = get(view_server, "/static/app.js")
    assert status == 200 and headers["Content-Type"].startswith("text/javascript")
    assert get(view_server, "/static/style.css")[0] == 200
    assert get(view_server, "/static/app.js", method="HEAD")[2] == b""
    status, _, body = get(view_server, "/api/session")
    sess = json.loads(body)
    assert sess["mode"] == "view"
    assert [r["name"] for r in sess["recordings"]] == ["a.npz", "sub/b.npz"]  # foreign skipped
    assert sess["recordings"][0]["table"] and not sess["recordings"][1]["table"]
    status, _, body = get(view_server, "/api/recording/0")
    p = json.loads(body)
    rec = Recording.load(rec_dir / "a.npz")
    robots = np.frombuffer(base64.b64decode(p["robots"]), "<f4").reshape(rec.robots.shape)
    assert np.array_equal(robots, rec.robots)
    # the table travels as diffs; rebuilt, it is the recording's
    tb = p["table"]
    S, A = tb["S"], tb["A"]
    table = np.empty((rec.n_ticks, S * A), np.float32)
    table[:] = np.frombuffer(base64.b64decode(tb["initial"]), "<f4")
    ticks = np.frombuffer(base64.b64decode(tb["ticks"]), "<i4")
    index = np.frombuffer(base64.b64decode(tb["index"]), "<i4")
    value = np.frombuffer(base64.b64decode(tb["value"]), "<f4")
    for t in range(1, rec.n_ticks):
        table[t] = table[t - 1]
        sel = ticks == t
        table[t, index[sel]] = value[sel]
    assert np.array_equal(table.reshape(rec.table.shape), rec.table)
    assert json.loads(get(view_server, "/api/recording/1")[2])["table"] is None


@pytest.mark.parametrize("path", [
    "/static/../recording.py", "/static/%2e%2e/server.py", "/static/..%2fserver.py",
    "/../../../../etc/passwd", "/static/../../../../../../etc/passwd", "//etc/passwd",
    "/static/%00app.js", "/static/app.js%00", "/static/..\\server.py", "/static/%5c..%5cx",
    "/etc/passwd", "/static/", "/static/labels.py", "/static/./app.js", "/api/recording/../0",
    "/api/recording/-1", "/api/recording/2", "/api/recording/99999999", "/api/recording/0x1",
    "/api/stream", "/api/control", "/static/%ff%fe", "/src/antsoccer/viewer/server.py",
    "/static/app.js/..", "/.git/config", "/index.html/../static/app.js",
])
def test_paths_outside_the_page_are_refused(view_server, path):
    reply = raw(view_server, f"GET {path} HTTP/1.0\r\n\r\n".encode("latin-1"))
    assert status_of(reply) in (400, 403, 404), reply[:200]
    assert b"import " not in reply and b"root:" not in reply


def test_absolute_urls_and_foreign_hosts_are_refused(view_server):
    port = view_server.server_address[1]
    assert status_of(raw(view_server, b"GET http://example.com/ HTTP/1.0\r\n\r\n")) == 403
    assert status_of(raw(view_server, b"GET /etc/passwd HTTP/1.0\r\n\r\n")) == 404
    rebind = b"GET /api/session HTTP/1.1\r\nHost: evil.example:%d\r\n\r\n" % port
    assert status_of(raw(view_server, rebind)) == 403
    ok = b"GET /api/session HTTP/1.1\r\nHost: localhost:%d\r\nConnection: close\r\n\r\n" % port
    assert status_of(raw(view_server, ok)) == 200


# -- malformed requests ------------------------------------------------------------------


MALFORMED = [
    b"\x00\x01\x02\x03\r\n\r\n",
    b"GET\r\n\r\n",
    b"GET / HTTP/9.9\r\n\r\n",
    b"GET / HTTP/1.1\r\nno colon here\r\n\r\n",
    b"GET /" + b"a" * 70000 + b" HTTP/1.1\r\n\r\n",
    b"BREW /pot HTTP/1.1\r\n\r\n",
    b"GET / HTTP/1.1\r\n" + b"X-Big: " + b"b" * 70000 + b"\r\n\r\n",
    b"POST /api/control HTTP/1.1\r\nContent-Length: 5\r\n\r\n{}",
    b"\xff\xfe\xfd GET / HTTP/1.1\r\n\r\n",
    b"GET /%E0%A4%A HTTP/1.0\r\n\r\n",
    b"",
]


@pytest.mark.parametrize("request_bytes", MALFORMED, ids=range(len(MALFORMED)))
def test_malformed_requests_are_answered_and_not_fatal(view_server, request_bytes):
    reply = raw(view_server, request_bytes)
    # an answer with a status line, or (to a request line without a valid HTTP version,
    # as HTTP/0.9 had) the bare error page, or a closed connection; and the server lives
    assert reply == b"" or status_of(reply) >= 200 or b"Error code: " in reply
    if request_bytes.startswith((b"GET /aaaa", b"BREW", b"GET / HTTP/9")):
        assert b"Error code: " in reply or status_of(reply) >= 400
    assert alive(view_server)


def test_a_client_that_sends_half_a_request_does_not_block_others(view_server):
    s = socket.create_connection(("127.0.0.1", view_server.server_address[1]))
    s.sendall(b"GET /api/sess")  # and then nothing
    try:
        assert alive(view_server)
    finally:
        s.close()


# -- live --------------------------------------------------------------------------------


def read_events(sock, want: int, timeout=10.0) -> list[tuple[str, str]]:
    sock.settimeout(timeout)
    buf = b""
    events = []
    deadline = time.monotonic() + timeout
    while len(events) < want and time.monotonic() < deadline:
        chunk = sock.recv(65536)
        if not chunk:
            break
        buf += chunk
        while b"\n\n" in buf:
            block, buf = buf.split(b"\n\n", 1)
            lines = block.decode().splitlines()
            ev = next((ln[7:] for ln in lines if ln.startswith("event: ")), None)
            data = "".join(ln[6:] for ln in lines if ln.startswith("data: "))
            if ev:
                events.append((ev, data))
    return events


def open_stream(server) -> socket.socket:
    s = socket.create_connection(("127.0.0.1", server.server_address[1]), timeout=10)
    s.sendall(b"GET /api/stream HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
    return s


def control(server, cmd, value=None):
    body = json.dumps({"cmd": cmd, "value": value})
    status, _, data = get(server, "/api/control", "POST", body,
                          {"Content-Type": "application/json"})
    return status, json.loads(data)


def test_stream_sends_init_frames_and_state(live_server):
    s = open_stream(live_server)
    try:
        events = read_events(s, 6)
    finally:
        s.close()
    kinds = [e for e, _ in events]
    assert kinds[0] == "init" and "frames" in kinds and "state" in kinds
    init = json.loads(events[0][1])
    assert init["n"] == 10 and init["table"]["S"] == 81  # the fake game's table
    assert init["infos"][1]["kind"] == "market"
    frames = [f for e, d in events if e == "frames" for f in json.loads(d)]
    assert [f["t"] for f in frames] == list(range(len(frames)))  # in order, from kick-off
    assert len(frames[0]["r"]) == 30 and len(frames[0]["c"]) == 20


def test_controls_pause_step_speed_restart(live_server):
    status, st = control(live_server, "pause")
    assert status == 200 and st["playing"] is False
    t0 = control(live_server, "speed", 3)[1]["tick"]
    time.sleep(0.3)
    assert control(live_server, "speed", 3)[1]["tick"] == t0  # paused: the clock stands
    control(live_server, "step", 5)
    deadline = time.monotonic() + 5
    while control(live_server, "pause")[1]["tick"] != t0 + 5 and time.monotonic() < deadline:
        time.sleep(0.02)
    assert control(live_server, "pause")[1]["tick"] == t0 + 5
    assert control(live_server, "speed", 100)[1]["speed"] == 32.0  # clamped to x32
    assert control(live_server, "speed", 0.01)[1]["speed"] == 0.25
    st = control(live_server, "speed", 3)[1]
    assert st["speed"] in (2.0, 4.0)
    game = st["game"]
    control(live_server, "restart")
    deadline = time.monotonic() + 5
    while control(live_server, "play")[1]["game"] == game and time.monotonic() < deadline:
        time.sleep(0.02)
    st = control(live_server, "play")[1]
    assert st["game"] == game + 1 and st["playing"]
    for bad in ({"cmd": "fly"}, {"cmd": "step", "value": "x"}, {"cmd": "step", "value": 0},
                {"cmd": "speed", "value": "fast"}, {"nocmd": 1}, [1, 2]):
        status, _, data = get(live_server, "/api/control", "POST", json.dumps(bad),
                              {"Content-Type": "application/json"})
        assert status == 400, bad
    assert get(live_server, "/api/control", "POST", "{nope",
               {"Content-Type": "application/json"})[0] == 400
    assert get(live_server, "/api/control", "POST", '{"cmd": "pause"}',
               {"Content-Type": "text/plain"})[0] == 415
    assert get(live_server, "/api/control", "POST", "x" * 5000,
               {"Content-Type": "application/json"})[0] == 413
    assert get(live_server, "/api/control", "POST", '{"cmd": "pause"}',
               {"Content-Type": "application/json",
                "Origin": "http://evil.example"})[0] == 403


def test_clients_that_vanish_mid_stream_are_survived(live_server):
    before = threading.active_count()
    for i in range(12):
        s = open_stream(live_server)
        read_events(s, 2)
        if i % 2:  # an abrupt reset rather than a polite close
            s.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
        s.close()
    # a client that stops reading but keeps its socket open
    stuck = open_stream(live_server)
    stuck.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1024)
    try:
        s = open_stream(live_server)
        events = read_events(s, 3)
        s.close()
        assert events[0][0] == "init" and alive(live_server)
        status, st = control(live_server, "play")
        assert status == 200 and st["error"] is None
    finally:
        stuck.close()
    deadline = time.monotonic() + 10
    while threading.active_count() > before + 2 and time.monotonic() < deadline:
        time.sleep(0.1)  # handlers notice on their next write (frames or keep-alive)
    assert threading.active_count() <= before + 2


def test_live_game_is_the_played_game():
    """Stepping a LiveGame tick by tick is Game.run: same frames, commands and goals."""
    from antsoccer.config import MatchConfig, RulesConfig
    from antsoccer.live import record_game
    from antsoccer.match import play_game

    cfg = MatchConfig(rules=RulesConfig(length_s=4))
    a = play_game("gotoball", "braitenberg", 7, cfg, record=True).recording
    b = record_game("gotoball", "braitenberg", 7, cfg)
    for name in ("robots", "ball", "score", "aux", "commands"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert a.meta["goals"] == b.meta["goals"]
    assert a.team_info == b.team_info and a.team_info[1]["kind"] == "braitenberg"
    assert b.table.shape == (b.n_ticks, LearnerConfig().n_states, 5) and b.meta["table_side"] == 1
    assert np.allclose(b.table.sum(axis=2), 1.0, atol=1e-5)


def test_live_game_steps_are_the_recorded_game():
    """`watch` steps LiveGame frame by frame; record_game fills arrays: the same game, the
    same table at every tick."""
    from antsoccer.config import MatchConfig, RulesConfig
    from antsoccer.live import LiveGame, record_game

    cfg = MatchConfig(rules=RulesConfig(length_s=4))
    rec = record_game("braitenberg", "brian", 3, cfg)
    live = LiveGame("braitenberg", "brian", 3, cfg)
    t = 0
    while (fr := live.step()) is not None:
        assert np.array_equal(fr["robots"], rec.robots[t]) and np.array_equal(fr["aux"],
                                                                               rec.aux[t])
        assert np.array_equal(fr["commands"], rec.commands[t])
        assert np.array_equal(fr["table"], rec.table[t]), t
        t += 1
    assert t == rec.n_ticks and live.goals() == rec.meta["goals"]


# -- the commands' refusals --------------------------------------------------------------


def one_line(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    return err


def test_view_refuses_bad_targets(tmp_path, capsys, rec_dir):
    assert "no such file" in one_line(capsys, ["view", str(tmp_path / "missing.npz")])
    data = (rec_dir / "a.npz").read_bytes()
    (tmp_path / "cut.npz").write_bytes(data[: len(data) // 2])
    one_line(capsys, ["view", str(tmp_path / "cut.npz")])
    assert "not an antsoccer recording" in one_line(capsys, ["view", str(rec_dir / "foreign.npz")])
    (tmp_path / "empty").mkdir()
    assert "no antsoccer recordings" in one_line(capsys, ["view", str(tmp_path / "empty")])
    one_line(capsys, ["view", str(rec_dir / "a.npz"), "--port", "70000"])


def test_watch_refuses_a_table_nobody_takes(tmp_path, capsys):
    err = one_line(capsys, ["watch", "gotoball", "null", "--table", str(tmp_path / "t.json")])
    assert "--table is for the learning team" in err
    err = one_line(capsys, ["watch", "braitenberg", "null", "--table", str(tmp_path / "t.json")])
    assert "no such file" in err
    (tmp_path / "bad.json").write_text("{not json")
    one_line(capsys, ["watch", "braitenberg", "null", "--table", str(tmp_path / "bad.json")])
    assert "unknown team" in one_line(capsys, ["watch", "nobody", "null"])


def test_live_game_waits_for_its_first_client():
    """`watch` opened late still shows the kick-off: the clock starts with the first client."""
    app = LiveApp(FakeGame, title="fake", speed=32.0, playing=True)
    server = make_server(app)
    serve_in_thread(server)
    try:
        time.sleep(0.5)  # at x32 an unwatched clock would have played ~300 ticks by now
        st = app.state()
        assert st["tick"] == 1 and st["waiting"] and not st["over"]  # frame 0 only
        s = open_stream(server)
        try:
            read_events(s, 3)
            deadline = time.monotonic() + 5
            while app.state()["tick"] <= 1 and time.monotonic() < deadline:
                time.sleep(0.02)
            assert app.state()["tick"] > 1 and not app.state()["waiting"]
        finally:
            s.close()
    finally:
        shutdown(server)
