"""Fixtures of the importer tests: a real HTTP server on 127.0.0.1 and the page folders.

``http_server`` serves ``tests/fixtures/importer/`` and any response a test configures with
``route()`` / ``redirect()`` (status, headers, body, delays, bodies without Content-Length), so
fetch tests exercise real sockets without ever leaving the loopback interface.
"""
from __future__ import annotations

import mimetypes
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import urlsplit

import pytest

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures" / "importer"
SHARED_HTML = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "html"
SHARED_HOWTOS = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "howtos" / "comp_ehow"


@dataclass
class Route:
    """A canned response. ``delay`` sleeps before the headers; ``chunk_delay`` between chunks."""

    status: int = 200
    body: bytes = b""
    headers: dict[str, str] = field(default_factory=dict)
    delay: float = 0.0
    chunk_size: int = 65536
    chunk_delay: float = 0.0
    send_length: bool = True


class LoopbackServer:
    """A threaded HTTP/1.1 server on 127.0.0.1 with a free port."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.routes: dict[str, Route] = {}
        self.requests: list[tuple[str, str]] = []   # (path, Host header) in arrival order
        handler = _make_handler(self)
        self._httpd = ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self._httpd.daemon_threads = True
        self._httpd.block_on_close = False
        self.port: int = self._httpd.server_address[1]
        self._thread = threading.Thread(target=self._httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)

    def url(self, path: str = "/") -> str:
        return f"http://127.0.0.1:{self.port}/{path.lstrip('/')}"

    def route(self, path: str, body: bytes | str = b"", status: int = 200,
              content_type: str | None = "text/html; charset=utf-8", **kwargs) -> str:
        """Answer ``path`` with a canned response; returns the full URL."""
        route = Route(status=status, body=body.encode() if isinstance(body, str) else body, **kwargs)
        if content_type is not None:
            route.headers.setdefault("Content-Type", content_type)
        self.routes["/" + path.lstrip("/")] = route
        return self.url(path)

    def redirect(self, path: str, location: str, status: int = 302) -> str:
        return self.route(path, status=status, content_type=None, headers={"Location": location})

    def start(self) -> "LoopbackServer":
        self._thread.start()
        return self

    def stop(self) -> None:
        self._httpd.shutdown()
        self._httpd.server_close()
        self._thread.join(timeout=5)

    def response_for(self, path: str) -> Route:
        if path in self.routes:
            return self.routes[path]
        target = (self.root / path.lstrip("/")).resolve()
        if self.root.resolve() in target.parents and target.is_file():
            kind = mimetypes.guess_type(target.name)[0] or "application/octet-stream"
            if kind.startswith("text/"):
                kind += "; charset=utf-8"
            return Route(body=target.read_bytes(), headers={"Content-Type": kind})
        return Route(status=404, body=b"not found", headers={"Content-Type": "text/plain"})


def _make_handler(server: LoopbackServer) -> type[BaseHTTPRequestHandler]:
    class Handler(BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"

        def do_GET(self) -> None:  # noqa: N802 - http.server's naming
            path = urlsplit(self.path).path
            server.requests.append((path, self.headers.get("Host", "")))
            route = server.response_for(path)
            time.sleep(route.delay)
            try:
                self.send_response(route.status)
                for key, value in route.headers.items():
                    self.send_header(key, value)
                if route.send_length:
                    self.send_header("Content-Length", str(len(route.body)))
                else:
                    self.send_header("Connection", "close")
                    self.close_connection = True
                self.end_headers()
                for start in range(0, len(route.body), route.chunk_size):
                    self.wfile.write(route.body[start:start + route.chunk_size])
                    self.wfile.flush()
                    time.sleep(route.chunk_delay)
            except (BrokenPipeError, ConnectionResetError):
                self.close_connection = True

        def log_message(self, format: str, *args) -> None:  # noqa: A002 - keep test output quiet
            pass

    return Handler


@pytest.fixture
def http_server():
    """A ``LoopbackServer`` serving tests/fixtures/importer/; stopped after the test."""
    server = LoopbackServer(FIXTURES).start()
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture
def shared_html() -> Path:
    """The saved real pages of ../shared/data/html, or a skip when that folder is absent."""
    if not SHARED_HTML.is_dir():
        pytest.skip(f"shared real pages not found at {SHARED_HTML} (fresh clone without ../shared)")
    return SHARED_HTML


@pytest.fixture(scope="session")
def parse():
    """The shipped importer's semantic parser: step text -> its ``Instr`` list."""
    from app.importer.service import get_importer

    parser = get_importer().parser
    return lambda text: parser.parse_step(text).instructions


def core(ins):
    """An instruction's core as the gold scoring compares it: verb, objects, (prep, landmarks)."""
    return (ins.verb.lemma, tuple(o.noun.lemma for o in ins.objects),
            frozenset((p.word, tuple(o.noun.lemma for o in p.objects)) for p in ins.preps))
