"""The viewer's local web server: the static page, recordings, and a live game as a stream.

Standard library only (:class:`http.server.ThreadingHTTPServer`).  It binds to 127.0.0.1
and nothing else, answers only these requests and 404 (403 for paths that try to climb
out with ``..``, NUL bytes or backslashes, and for a foreign ``Host``/``Origin``) to
anything else:

=========================  =================================================================
``GET /``                  the page (``static/index.html``)
``GET /static/NAME``       a file of the package's ``viewer/static`` folder (exact names)
``GET /api/session``       JSON: mode ("view" or "live"), title, the recordings, the labels
``GET /api/recording/I``   view mode: recording number I of the list, as JSON (arrays are
                           base64 of little-endian typed arrays; the table as tick diffs)
``GET /api/stream``        live mode: Server-Sent Events ``init`` (meta of the game),
                           ``frames`` (a JSON list of frames), ``state`` (playing, speed...)
``POST /api/control``      live mode: JSON ``{"cmd": "play"|"pause"|"toggle"|"step"|
                           "speed"|"restart", "value": ...}``; answers the state
=========================  =================================================================

A recording is never served as a file: the server reads the files it was given at start
and serves their contents by number.  A client that goes away mid-stream only ends its
own handler; a malformed request gets a 4xx answer and never stops the server.
"""

from __future__ import annotations

import base64
import json
import re
import socket
import sys
import threading
import time
from collections.abc import Callable
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote, urlsplit

import numpy as np

from antsoccer.errors import ConfigError, FileFormatError
from antsoccer.recording import FORMAT, VERSION, Recording, natural_key
from antsoccer.viewer.labels import page_labels, side_infos

HOST = "127.0.0.1"
STATIC = Path(__file__).resolve().parent / "static"
CONTENT_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
                 ".css": "text/css; charset=utf-8", ".svg": "image/svg+xml",
                 ".png": "image/png", ".ico": "image/x-icon"}
SPEEDS = (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0)
MAX_BODY = 4096
MAX_RECORDINGS = 2000
CSP = ("default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
       "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'")
DISCONNECTS = (BrokenPipeError, ConnectionResetError, ConnectionAbortedError, TimeoutError,
               socket.timeout)


def b64(array: np.ndarray, dtype: str) -> str:
    return base64.b64encode(np.ascontiguousarray(array, dtype=dtype).tobytes()).decode()


def table_diffs(table: np.ndarray) -> dict:
    """A [T, S, 5] table as its first tick and the entries that change afterwards."""
    T, S, A = table.shape
    flat = table.reshape(T, S * A)
    ticks, index = np.nonzero(flat[1:] != flat[:-1])
    return {"S": int(S), "A": int(A), "initial": b64(flat[0], "<f4"),
            "ticks": b64(ticks + 1, "<i4"), "index": b64(index, "<i4"),
            "value": b64(flat[ticks + 1, index], "<f4")}


def recording_payload(rec: Recording, name: str) -> dict:
    """The JSON the page reads for one recording (see the module docstring)."""
    meta = rec.meta
    return {
        "name": name, "meta": meta, "infos": side_infos(meta), "n_ticks": rec.n_ticks,
        "n": rec.n_robots, "dt": rec.dt,
        "robots": b64(rec.robots, "<f4"), "ball": b64(rec.ball, "<f4"),
        "score": b64(rec.score, "<i2"), "aux": b64(rec.aux, "<i2"),
        "commands": None if rec.commands is None else b64(rec.commands, "<f4"),
        "table": None if rec.table is None else dict(table_diffs(rec.table),
                                                     side=int(meta["table_side"])),
    }


# -- view mode -------------------------------------------------------------------------


def find_recordings(target: str | Path) -> tuple[list[Path], Path]:
    """The recordings to show for FILE or RUN_DIR (every *.npz under it), and the base
    folder their names are relative to."""
    target = Path(target)
    if target.is_dir():
        files = sorted((p for p in target.rglob("*.npz") if p.is_file()), key=natural_key)
        return files[:MAX_RECORDINGS], target
    if not target.exists():
        raise FileFormatError(f"cannot read recording {str(target)!r}: no such file or folder")
    return [target], target.parent


class ViewApp:
    """View mode: the recordings given at start (a folder's are listed from their meta and
    score only; a game is read in full, and checked, when the page asks for it)."""

    mode = "view"

    def __init__(self, target: str | Path):
        files, base = find_recordings(target)
        single = Path(target).is_file()
        self.entries: list[dict] = []
        self.skipped: list[str] = []
        self._cache: dict[int, bytes] = {}
        self._lock = threading.Lock()
        if single:
            Recording.load(files[0])  # a bad file is the user's error: one line, exit 2
        for path in files:
            try:
                summary = peek(path)
            except FileFormatError as exc:
                self.skipped.append(str(exc))
                continue
            name = path.name if single else path.relative_to(base).as_posix()
            self.entries.append({"path": path, "name": name, "summary": summary})
        if not self.entries:
            raise FileFormatError(f"no antsoccer recordings (*.npz) under {str(target)!r}"
                                  + (f" ({len(self.skipped)} unreadable)" if self.skipped
                                     else ""))
        self.title = (self.entries[0]["name"] if single
                      else f"{Path(target).resolve().name}/ ({len(self.entries)} games)")

    def session(self) -> dict:
        return {"mode": self.mode, "title": self.title, "labels": page_labels(),
                "recordings": [dict(e["summary"], id=i, name=e["name"])
                               for i, e in enumerate(self.entries)]}

    def recording_json(self, i: int) -> tuple[int, bytes]:
        """(HTTP status, JSON body) of recording number i."""
        if not 0 <= i < len(self.entries):
            return 404, json.dumps({"error": "no such recording", "status": 404}).encode()
        with self._lock:
            if i in self._cache:
                return 200, self._cache[i]
        entry = self.entries[i]
        try:
            rec = Recording.load(entry["path"])
        except FileFormatError as exc:  # truncated, changed or gone since start
            return 422, json.dumps({"error": str(exc), "status": 422}).encode()
        data = json.dumps(recording_payload(rec, entry["name"])).encode()
        with self._lock:
            if len(self._cache) >= 4:
                self._cache.pop(next(iter(self._cache)))
            self._cache[i] = data
        return 200, data

    def close(self) -> None:
        pass


def peek(path: Path) -> dict:
    """A recording's summary from its meta and score arrays only (FileFormatError if it is
    not a recording)."""
    try:
        with np.load(path, allow_pickle=False) as z:
            if "meta" not in z.files or "score" not in z.files:
                raise ValueError("missing meta or score")
            meta = json.loads(z["meta"].tobytes().decode())
            score = z["score"]
            if not (isinstance(meta, dict) and meta.get("format") == FORMAT
                    and meta.get("version") == VERSION) or score.ndim != 2 or not len(score):
                raise ValueError("not a recording of this version")
            dt = float(meta["config"]["rules"]["dt"])
            teams = [str(t) for t in meta["teams"]][:2]
            return {"teams": teams, "seed": meta.get("seed"), "ticks": int(len(score)),
                    "length_s": round((len(score) - 1) * dt, 3),
                    "score": [int(v) for v in score[-1]],
                    "goals": len(meta.get("goals") or []),
                    "table": "table" in z.files, "commands": "commands" in z.files}
    except Exception as exc:
        raise FileFormatError(f"{str(path)!r} is not an antsoccer recording "
                              f"({type(exc).__name__}: {exc})".replace("\n", " ")) from None


# -- live mode -------------------------------------------------------------------------


def _frame_json(fr: dict) -> str:
    """One frame as compact JSON: t, r (robots x, y, h flat), b, s, a (aux flat),
    c (commands flat), q ([[flat index, probability], ...] table entries that changed)."""
    out = {
        "t": fr["t"],
        "r": np.round(fr["robots"].astype(np.float64), 5).ravel().tolist(),
        "b": np.round(fr["ball"].astype(np.float64), 5).tolist(),
        "s": fr["score"].tolist(),
        "a": fr["aux"].ravel().tolist(),
        "c": np.round(fr["commands"].astype(np.float64), 4).ravel().tolist(),
    }
    if fr.get("table") is not None and len(fr["changed"]):
        flat = fr["table"].ravel()
        out["q"] = [[int(i), round(float(flat[i]), 6)] for i in fr["changed"]]
    return json.dumps(out, separators=(",", ":"))


class LiveApp:
    """Live mode: one game, stepped by a thread at real time x speed; every client of the
    stream sees the same game.  ``make_game()`` returns a fresh
    :class:`~antsoccer.live.LiveGame` (called at start and on restart).

    The clock starts when the first client opens the stream (or sends a control): a page
    opened late still sees the kick-off, not "game over"."""

    mode = "live"

    def __init__(self, make_game: Callable, title: str = "", speed: float = 1.0,
                 playing: bool = True):
        self.make_game = make_game
        self.title = title
        self.cond = threading.Condition()
        self.wake = threading.Event()
        self.closed = False
        self.speed = self._speed(speed)
        self.playing = bool(playing)
        self.pending_steps = 0
        self.restart_requested = False
        self.version = 0
        self.error = None
        self.watched = False  # no client yet: the clock waits at the kick-off
        # errors (a bad table...) surface here, before serving; the first step (frame 0)
        # also compiles the kernels, before the clock runs
        self._install(make_game())
        self.thread = threading.Thread(target=self._run, name="antsoccer-live", daemon=True)
        self.thread.start()

    @staticmethod
    def _speed(value) -> float:
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ConfigError(f"speed must be a number, got {value!r}") from None
        if v != v:
            raise ConfigError("speed must be a number, got nan")
        return min(SPEEDS, key=lambda s: abs(np.log2(s) - np.log2(min(max(v, 0.25), 32.0))))

    def _install(self, game) -> None:
        init = {"meta": game.meta(), "n_ticks": game.n_ticks, "n": game.n,
                "dt": float(game.dt)}
        init["infos"] = side_infos(init["meta"])
        p = game.probabilities()
        init["table"] = (None if p is None else
                         {"side": game.table_side, "S": int(p.shape[0]), "A": int(p.shape[1]),
                          "values": [round(float(v), 6) for v in p.ravel()]})
        first = game.step()  # frame 0 at once: a paused game shows its kick-off
        with self.cond:
            self.game = game
            self.game_no = getattr(self, "game_no", -1) + 1
            self.init_json = json.dumps(init)
            self.frames: list[str] = [] if first is None else [_frame_json(first)]
            self.version += 1
            self.cond.notify_all()

    def state(self) -> dict:
        with self.cond:
            return self._state()

    def _state(self) -> dict:  # with self.cond held
        return {"playing": self.playing, "speed": self.speed, "tick": self.game.tick,
                "over": self.game.over, "game": self.game_no, "error": self.error,
                "n_ticks": self.game.n_ticks, "version": self.version,
                "waiting": not self.watched}

    def _first_client(self) -> None:  # with self.cond held
        if not self.watched:
            self.watched = True
            self.version += 1
            self.wake.set()

    def control(self, cmd: str, value=None) -> dict:
        """Apply one control command; a ConfigError for a bad one."""
        with self.cond:
            self._first_client()
            if cmd == "play":
                self.playing = True
            elif cmd == "pause":
                self.playing = False
            elif cmd == "toggle":
                self.playing = not self.playing
            elif cmd == "step":
                try:
                    n = 1 if value is None else int(value)
                except (TypeError, ValueError):
                    raise ConfigError(f"step takes a tick count, got {value!r}") from None
                if not 1 <= n <= 10000:
                    raise ConfigError(f"step takes 1..10000 ticks, got {n}")
                self.playing = False
                self.pending_steps += n
            elif cmd == "speed":
                self.speed = self._speed(value)
            elif cmd == "restart":
                self.restart_requested = True
                self.playing = True
            else:
                raise ConfigError(f"unknown command {cmd!r}")
            self.version += 1
            self.cond.notify_all()
        self.wake.set()
        return self.state()

    def _run(self) -> None:
        self._last = time.monotonic()
        self._carry = 0.0
        while not self.closed:
            try:
                self._tick_loop_once()
            except Exception as exc:  # a team or the world raised: stop the clock, say why
                with self.cond:
                    self.error = f"the game stopped: {type(exc).__name__}: {exc}"
                    self.playing = False
                    self.version += 1
                    self.cond.notify_all()
                print(f"antsoccer viewer: {self.error}", file=sys.stderr)
            self.wake.wait(1 / 60)
            self.wake.clear()

    def _tick_loop_once(self) -> None:
        if self.restart_requested:
            self.restart_requested = False
            game = self.make_game()
            self.error = None
            self._install(game)
            self._carry, self._last = 0.0, time.monotonic()
        game = self.game
        now = time.monotonic()
        with self.cond:
            playing, steps = self.playing and self.watched, self.pending_steps
            self.pending_steps = 0
            dt_tick = game.dt / self.speed
        if playing and not game.over:
            # a stall (a slow tick, the machine busy) is not made up for: at most 0.25 s
            self._carry += min(now - self._last, 0.25) / dt_tick
            n = int(self._carry)
            self._carry -= n
        else:
            self._carry = 0.0
            n = steps
        self._last = now
        batch = []
        for _ in range(n):
            fr = game.step()
            if fr is None:
                break
            batch.append(_frame_json(fr))
        with self.cond:
            if batch and game is self.game:
                self.frames.extend(batch)
                self.version += 1
            if game.over and self.playing:
                self.playing = False
                self.version += 1
            self.cond.notify_all()

    def session(self) -> dict:
        return {"mode": self.mode, "title": self.title, "labels": page_labels(),
                "recordings": [], "state": self.state()}

    def events(self, timeout: float = 10.0):
        """Yield SSE messages (event, data) for one client, from the game's start; yields
        None after `timeout` s without news (the caller sends a keep-alive)."""
        game_no = -1
        sent = 0
        version = -1
        with self.cond:
            self._first_client()
        while not self.closed:
            out = []
            with self.cond:
                if (game_no == self.game_no and sent >= len(self.frames)
                        and version == self.version):
                    self.cond.wait(timeout)
                if self.closed:
                    return
                if game_no != self.game_no:
                    game_no, sent = self.game_no, 0
                    out.append(("init", self.init_json))
                frames = self.frames[sent: sent + 600]
                sent += len(frames)
                changed = version != self.version
                version = self.version
                state = self._state() if changed or out else None
            if frames:
                out.append(("frames", "[" + ",".join(frames) + "]"))
            if state is not None:
                out.append(("state", json.dumps(state)))
            if not out:
                yield None
            yield from out

    def close(self) -> None:
        with self.cond:
            self.closed = True
            self.cond.notify_all()
        self.wake.set()
        self.thread.join(timeout=5)


# -- HTTP ------------------------------------------------------------------------------

_SAFE_NAME = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$")


def static_files() -> dict[str, Path]:
    return {p.name: p for p in STATIC.iterdir() if p.is_file() and _SAFE_NAME.match(p.name)}


class Handler(BaseHTTPRequestHandler):
    server_version = "antsoccer-viewer"
    sys_version = ""
    protocol_version = "HTTP/1.0"
    timeout = 20  # s: a client that stops sending (or reading) is dropped
    app = None  # set on the subclass made by make_server
    statics: dict = {}

    def log_message(self, format, *args):  # quiet; errors are answered, not printed
        pass

    # -- helpers --
    def _send(self, status: int, body: bytes, ctype: str, head: bool = False,
              extra: dict | None = None) -> None:
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Content-Security-Policy", CSP)
        self.send_header("Referrer-Policy", "no-referrer")
        for k, v in (extra or {}).items():
            self.send_header(k, v)
        self.end_headers()
        if not head:
            self.wfile.write(body)

    def _json(self, obj, status: int = 200, head: bool = False) -> None:
        self._send(status, json.dumps(obj).encode(), "application/json", head)

    def _error(self, status: int, message: str, head: bool = False) -> None:
        self._json({"error": message, "status": status}, status, head)

    def _host_ok(self) -> bool:
        """Refuse requests a web page elsewhere could make us answer (DNS rebinding)."""
        port = self.server.server_address[1]
        allowed = {f"127.0.0.1:{port}", f"localhost:{port}", "127.0.0.1", "localhost"}
        host = self.headers.get("Host")
        if host is not None and host.strip().lower() not in allowed:
            return False
        origin = self.headers.get("Origin")
        return origin is None or origin.strip().lower() in {f"http://{h}" for h in allowed}

    def _route(self) -> str | None:
        """The request's decoded path, or None after answering a refused one."""
        raw = self.path
        if not raw.startswith("/"):
            self._error(HTTPStatus.FORBIDDEN, "only paths on this server")
            return None
        path = unquote(urlsplit(raw).path, errors="strict")
        if ("\x00" in path or "\\" in path or "/../" in path + "/" or "/./" in path + "/"
                or "//" in path):
            self._error(HTTPStatus.FORBIDDEN, "forbidden path")
            return None
        if not self._host_ok():
            self._error(HTTPStatus.FORBIDDEN, "foreign host or origin")
            return None
        return path

    # -- methods --
    def do_GET(self):
        self._guarded(self._get, head=False)

    def do_HEAD(self):
        self._guarded(self._get, head=True)

    def do_POST(self):
        self._guarded(self._post, head=False)

    def _guarded(self, fn, head: bool) -> None:
        try:
            fn(head)
        except DISCONNECTS:
            self.close_connection = True
        except UnicodeDecodeError:
            self._safe_error(HTTPStatus.BAD_REQUEST, "bad encoding", head)
        except Exception as exc:  # a bug: answer 500, keep serving
            print(f"antsoccer viewer: internal error on {self.path!r}: "
                  f"{type(exc).__name__}: {exc}", file=sys.stderr)
            self._safe_error(HTTPStatus.INTERNAL_SERVER_ERROR, "internal error", head)

    def _safe_error(self, status, message, head) -> None:
        try:
            self._error(status, message, head)
        except Exception:
            self.close_connection = True

    def _get(self, head: bool) -> None:
        path = self._route()
        if path is None:
            return
        app = self.app
        if path in ("/", "/index.html"):
            return self._static("index.html", head)
        if path.startswith("/static/"):
            return self._static(path[len("/static/"):], head)
        if path == "/api/session":
            return self._json(app.session(), head=head)
        if path.startswith("/api/recording/") and app.mode == "view":
            key = path[len("/api/recording/"):]
            if not (key.isdigit() and len(key) < 7):
                return self._error(HTTPStatus.NOT_FOUND, "no such recording", head)
            status, data = app.recording_json(int(key))
            return self._send(status, data, "application/json", head)
        if path == "/api/stream" and app.mode == "live":
            return self._stream(head)
        if path == "/favicon.ico":
            return self._send(HTTPStatus.NO_CONTENT, b"", "image/x-icon", head)
        return self._error(HTTPStatus.NOT_FOUND, "not found", head)

    def _static(self, name: str, head: bool) -> None:
        path = self.statics.get(name)
        if path is None:
            return self._error(HTTPStatus.NOT_FOUND, "not found", head)
        ctype = CONTENT_TYPES.get(path.suffix, "application/octet-stream")
        self._send(200, path.read_bytes(), ctype, head)

    def _post(self, head: bool) -> None:
        path = self._route()
        if path is None:
            return
        if path != "/api/control" or self.app.mode != "live":
            return self._error(HTTPStatus.NOT_FOUND, "not found")
        if self.headers.get_content_type() != "application/json":
            return self._error(HTTPStatus.UNSUPPORTED_MEDIA_TYPE, "send application/json")
        length = self.headers.get("Content-Length")
        if length is None or not length.strip().isdigit():
            return self._error(HTTPStatus.LENGTH_REQUIRED, "Content-Length required")
        if int(length) > MAX_BODY:
            return self._error(HTTPStatus.REQUEST_ENTITY_TOO_LARGE, "body too large")
        body = self.rfile.read(int(length))
        try:
            msg = json.loads(body.decode("utf-8"))
            if not isinstance(msg, dict) or not isinstance(msg.get("cmd"), str):
                raise ValueError("expected {\"cmd\": ...}")
            state = self.app.control(msg["cmd"], msg.get("value"))
        except (ValueError, UnicodeDecodeError, ConfigError) as exc:
            return self._error(HTTPStatus.BAD_REQUEST, f"bad control message: {exc}")
        self._json(state)

    def _stream(self, head: bool) -> None:
        self.close_connection = True
        self.send_response(200)
        self.send_header("Content-Type", "text/event-stream; charset=utf-8")
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.end_headers()
        if head:
            return
        self.wfile.write(b"retry: 1000\n\n")
        try:
            for msg in self.app.events():
                if getattr(self.server, "closing", False):
                    break
                if msg is None:
                    self.wfile.write(b": keep-alive\n\n")
                else:
                    event, data = msg
                    self.wfile.write(f"event: {event}\ndata: {data}\n\n".encode())
                self.wfile.flush()
        except DISCONNECTS + (OSError, ValueError):
            pass  # the client went away: only this handler ends


class ViewerServer(ThreadingHTTPServer):
    daemon_threads = True
    allow_reuse_address = True  # TIME_WAIT only; Linux never shares a listening port
    request_queue_size = 32
    closing = False

    def handle_error(self, request, client_address):
        exc = sys.exc_info()[1]
        if isinstance(exc, DISCONNECTS + (OSError,)):
            return
        print(f"antsoccer viewer: error serving {client_address}: {type(exc).__name__}: {exc}",
              file=sys.stderr)

    @property
    def url(self) -> str:
        return f"http://{HOST}:{self.server_address[1]}/"


def make_server(app, port: int = 0) -> ViewerServer:
    """A server for `app` (ViewApp or LiveApp) on 127.0.0.1:`port` (0: a free port)."""
    if not 0 <= int(port) <= 65535:
        raise ConfigError(f"--port must be in 0..65535, got {port}")
    handler = type("BoundHandler", (Handler,), {"app": app, "statics": static_files()})
    try:
        return ViewerServer((HOST, int(port)), handler)
    except OSError as exc:
        raise ConfigError(f"cannot listen on {HOST}:{port}: {exc.strerror or exc}") from None


def serve_in_thread(server: ViewerServer) -> threading.Thread:
    th = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.2},
                          name="antsoccer-http", daemon=True)
    th.start()
    return th


def shutdown(server: ViewerServer) -> None:
    server.closing = True
    server.RequestHandlerClass.app.close()
    server.shutdown()
    server.server_close()


def run_until_interrupted(server: ViewerServer, open_browser: bool = False,
                          out=sys.stdout) -> int:
    """Serve until Ctrl-C; print the URL first (and open it when asked)."""
    live = getattr(getattr(server.RequestHandlerClass, "app", None), "mode", "") == "live"
    wait = "; the game starts when the page opens" if live else ""
    print(f"antsoccer viewer at {server.url}  (Ctrl-C to stop{wait})", file=out, flush=True)
    if open_browser:
        import webbrowser

        threading.Timer(0.3, webbrowser.open, args=(server.url,)).start()
    th = serve_in_thread(server)
    try:
        while th.is_alive():
            th.join(0.5)
    except KeyboardInterrupt:
        pass
    finally:
        shutdown(server)
    print("viewer stopped", file=out)
    return 0
