"""Fetching: the SSRF guard, caps, timeouts, content types and decoding, over real loopback HTTP.

Guard tests replace name resolution (``socket.getaddrinfo``) for made-up host names and spy on
``socket.create_connection``; nothing ever connects anywhere but 127.0.0.1.
"""
from __future__ import annotations

import ipaddress
import socket

import pytest

from app.importer.errors import (
    BadContentTypeError,
    FetchError,
    FetchTimeoutError,
    FetchTooLargeError,
    HTTPStatusError,
    TooManyRedirectsError,
    UnreachableError,
    UnsafeURLError,
)
from app.importer.fetch import FetchLimits, fetch, resolve_and_check

LOOPBACK = FetchLimits(allow_hosts=frozenset({"127.0.0.1"}))
REAL_GETADDRINFO = socket.getaddrinfo
REAL_CREATE_CONNECTION = socket.create_connection


def _answer(address: str, port: int) -> tuple:
    family = socket.AF_INET6 if ":" in address else socket.AF_INET
    sockaddr = (address, port, 0, 0) if family == socket.AF_INET6 else (address, port)
    return (family, socket.SOCK_STREAM, socket.IPPROTO_TCP, "", sockaddr)


class FakeDNS(dict):
    """Host name -> addresses, or a callable giving the next answer (to play a rebinding server)."""

    def __init__(self) -> None:
        super().__init__()
        self.calls: list[str] = []


@pytest.fixture
def fake_dns(monkeypatch) -> FakeDNS:
    """``fake_dns["name.test"] = ["10.0.0.5"]``; IP literals go to the real (local) resolver, other names fail."""
    table = FakeDNS()

    def getaddrinfo(host, port, *args, **kwargs):
        table.calls.append(host)
        if host in table:
            answer = table[host]
            addresses = answer() if callable(answer) else answer
            return [_answer(a, int(port or 80)) for a in addresses]
        try:
            ipaddress.ip_address(host)
        except ValueError:   # never let a name reach a real DNS server
            raise socket.gaierror(socket.EAI_NONAME, "Name or service not known") from None
        return REAL_GETADDRINFO(host, port, *args, **kwargs)

    monkeypatch.setattr(socket, "getaddrinfo", getaddrinfo)
    return table


@pytest.fixture
def connections(monkeypatch):
    """Every address a TCP connection was opened to; any non-loopback address fails the test."""
    opened: list[tuple[str, int]] = []

    def create_connection(address, *args, **kwargs):
        opened.append((address[0], address[1]))
        assert address[0] in ("127.0.0.1", "::1"), f"tried to connect to {address}"
        return REAL_CREATE_CONNECTION(address, *args, **kwargs)

    monkeypatch.setattr(socket, "create_connection", create_connection)
    return opened


# --- the guard ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("address", "kind"),
    [
        ("10.0.0.5", "private"),
        ("192.168.1.20", "private"),
        ("169.254.169.254", "link-local"),
        ("127.0.0.1", "loopback"),
        ("::1", "loopback"),
        ("224.0.0.1", "multicast"),
        ("::ffff:10.0.0.1", "IPv4-mapped private"),
        ("::ffff:127.0.0.1", "IPv4-mapped loopback"),
        ("0.0.0.0", "unspecified"),
        ("240.0.0.1", "reserved"),
        ("fe80::1", "link-local"),
        ("fc00::7", "private"),
        ("100.64.0.9", "non-global"),
    ],
)
def test_non_public_address_is_refused_before_any_connection(fake_dns, connections, address, kind):
    fake_dns["howto.example.test"] = [address]
    with pytest.raises(UnsafeURLError) as err:
        fetch("http://howto.example.test/set-a-table")
    assert f"the {kind} address {ipaddress.ip_address(address)}" in str(err.value)
    assert connections == []


def test_one_private_address_among_public_ones_is_refused(fake_dns, connections):
    fake_dns["mixed.example.test"] = ["93.184.216.34", "10.0.0.5"]
    with pytest.raises(UnsafeURLError, match="10.0.0.5"):
        fetch("https://mixed.example.test/")
    assert connections == []


def test_public_address_passes_the_check_without_connecting(fake_dns):
    fake_dns["www.example.test"] = ["93.184.216.34", "2606:2800:220:1::1"]
    assert resolve_and_check("www.example.test", 443) == ["93.184.216.34", "2606:2800:220:1::1"]


@pytest.mark.parametrize("url", ["ftp://example.test/file", "file:///etc/passwd", "javascript:alert(1)",
                                 "gopher://127.0.0.1:70/", "http://", "not a url"])
def test_only_http_and_https_urls_with_a_host(url, connections):
    with pytest.raises(UnsafeURLError):
        fetch(url)
    assert connections == []


def test_loopback_server_is_refused_unless_allow_listed(http_server, connections):
    with pytest.raises(UnsafeURLError, match="loopback"):
        fetch(http_server.url("wikihow_set-a-table.html"))
    assert http_server.requests == [] and connections == []


def test_allow_list_lets_loopback_through(http_server):
    page = fetch(http_server.url("wikihow_set-a-table.html"), LOOPBACK)
    assert (page.status, page.content_type) == (200, "text/html")
    assert page.final_url == page.url == http_server.url("wikihow_set-a-table.html")
    assert "<b class=\"whb\">Place the spoon right next to the knife.</b>" in page.text


def test_connection_goes_to_the_vetted_address_with_the_original_host_header(http_server, fake_dns, connections):
    """Resolve once, connect to that IP: a second DNS answer (rebinding to 10.0.0.5) is never used."""
    answers = iter([["127.0.0.1"]] + [["10.0.0.5"]] * 5)
    fake_dns["cookbook.example.test"] = lambda: next(answers)
    limits = FetchLimits(allow_hosts=frozenset({"Cookbook.Example.Test"}))
    page = fetch(f"http://cookbook.example.test:{http_server.port}/generic_ol.html", limits)
    assert "Load a Dishwasher" in page.text
    assert page.final_url == f"http://cookbook.example.test:{http_server.port}/generic_ol.html"
    assert connections == [("127.0.0.1", http_server.port)]
    assert http_server.requests == [("/generic_ol.html", f"cookbook.example.test:{http_server.port}")]
    assert fake_dns.calls.count("cookbook.example.test") == 1


def test_redirect_to_a_private_address_is_refused_after_the_hop(http_server, fake_dns, connections):
    fake_dns["intranet.example.test"] = ["10.0.0.5"]
    start = http_server.redirect("go", "http://intranet.example.test/admin")
    with pytest.raises(UnsafeURLError, match="10.0.0.5"):
        fetch(start, LOOPBACK)
    assert [path for path, _ in http_server.requests] == ["/go"]
    assert connections == [("127.0.0.1", http_server.port)]


def test_redirect_to_cloud_metadata_ip_literal_is_refused(http_server, connections):
    start = http_server.redirect("meta", "http://169.254.169.254/latest/meta-data/", status=307)
    with pytest.raises(UnsafeURLError, match="link-local"):
        fetch(start, LOOPBACK)
    assert connections == [("127.0.0.1", http_server.port)]


# --- redirects, caps, timeouts ----------------------------------------------------------------


def test_relative_redirects_are_followed_within_the_cap(http_server):
    http_server.redirect("a", "/b", status=301)
    http_server.redirect("b", "c", status=308)
    http_server.redirect("c", "/recipe_graph.html", status=303)
    page = fetch(http_server.url("a"), FetchLimits(max_redirects=3, allow_hosts=LOOPBACK.allow_hosts))
    assert page.final_url == http_server.url("recipe_graph.html")
    assert "Easy Pancakes" in page.text


def test_redirect_cap(http_server):
    http_server.redirect("loop", "/loop")
    with pytest.raises(TooManyRedirectsError, match="more than 4 times"):
        fetch(http_server.url("loop"), FetchLimits(max_redirects=4, allow_hosts=LOOPBACK.allow_hosts))
    assert len(http_server.requests) == 5
    http_server.redirect("once", "/generic_ol.html")
    with pytest.raises(TooManyRedirectsError):
        fetch(http_server.url("once"), FetchLimits(max_redirects=0, allow_hosts=LOOPBACK.allow_hosts))


@pytest.mark.parametrize("send_length", [True, False], ids=["declared", "undeclared"])
def test_body_over_the_size_cap_is_refused(http_server, send_length):
    url = http_server.route("big", b"<p>" + b"x" * 50_000, send_length=send_length, chunk_size=4096)
    limits = FetchLimits(max_bytes=20_000, allow_hosts=LOOPBACK.allow_hosts)
    with pytest.raises(FetchTooLargeError, match="20000 bytes"):
        fetch(url, limits)


def test_body_at_the_size_cap_is_accepted(http_server):
    url = http_server.route("exact", b"y" * 20_000, send_length=False, content_type="text/plain")
    page = fetch(url, FetchLimits(max_bytes=20_000, allow_hosts=LOOPBACK.allow_hosts))
    assert len(page.text) == 20_000


def test_server_that_does_not_answer_in_time_hits_the_read_timeout(http_server):
    url = http_server.route("slow", "<p>late</p>", delay=1.5)
    with pytest.raises(FetchTimeoutError, match="timed out"):
        fetch(url, FetchLimits(read_timeout=0.3, allow_hosts=LOOPBACK.allow_hosts))


def test_server_dripping_bytes_hits_the_total_timeout(http_server):
    url = http_server.route("drip", b"<p>" + b"z" * 40, chunk_size=4, chunk_delay=0.1, send_length=False)
    with pytest.raises(FetchTimeoutError, match="longer than 0.4 s"):
        fetch(url, FetchLimits(read_timeout=5, total_timeout=0.4, allow_hosts=LOOPBACK.allow_hosts))


def test_closed_port_is_unreachable():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    with pytest.raises(UnreachableError, match="cannot connect"):
        fetch(f"http://127.0.0.1:{port}/", LOOPBACK)


def test_unknown_host_is_unreachable(fake_dns):
    with pytest.raises(UnreachableError, match="cannot resolve"):
        fetch("http://no-such-host.test/")


# --- status, content type, decoding ---------------------------------------------------------


@pytest.mark.parametrize("status", [404, 500, 304])
def test_error_status_is_reported_with_its_code(http_server, status):
    url = http_server.route("status", "<p>gone</p>", status=status)
    with pytest.raises(HTTPStatusError) as err:
        fetch(url, LOOPBACK)
    assert err.value.status == status and f"HTTP {status}" in str(err.value)


@pytest.mark.parametrize("content_type", ["image/png", "application/json", "application/pdf", None])
def test_non_page_content_types_are_refused(http_server, content_type):
    url = http_server.route("file", b"\x89PNG....", content_type=content_type)
    with pytest.raises(BadContentTypeError, match="not a web page"):
        fetch(url, LOOPBACK)


@pytest.mark.parametrize("content_type", ["text/plain; charset=utf-8", "application/xhtml+xml", "TEXT/HTML"])
def test_page_content_types_are_accepted(http_server, content_type):
    url = http_server.route("ok", "1. Put the cup on the table.", content_type=content_type)
    assert fetch(url, LOOPBACK).text == "1. Put the cup on the table."


def test_charset_from_header_meta_and_bom(http_server):
    words = "Crème brûlée für Zoë"
    latin = http_server.route("latin", words.encode("iso-8859-1"), content_type="text/html; charset=ISO-8859-1")
    meta = http_server.route("meta", b'<meta charset="windows-1252"><p>' + words.encode("cp1252"), content_type="text/html")
    bom = http_server.route("bom", b"\xef\xbb\xbf" + words.encode(), content_type="text/plain")
    bogus = http_server.route("bogus", words.encode(), content_type="text/html; charset=no-such-charset")
    assert fetch(latin, LOOPBACK).text == words
    assert words in fetch(meta, LOOPBACK).text
    assert fetch(bom, LOOPBACK).text == words
    assert fetch(bogus, LOOPBACK).text == words


def test_every_fetch_error_is_an_importer_error():
    from app.importer.errors import ImporterError
    for cls in (UnsafeURLError, FetchTimeoutError, FetchTooLargeError, TooManyRedirectsError,
                BadContentTypeError, HTTPStatusError, UnreachableError):
        assert issubclass(cls, FetchError) and issubclass(cls, ImporterError)


def test_https_keeps_the_host_name_for_sni_and_certificate_check(fake_dns, connections, tmp_path):
    """Pinned to 127.0.0.1, the TLS handshake still names (and verifies) cookbook.example.test."""
    import shutil
    import ssl
    import subprocess
    import threading

    if shutil.which("openssl") is None:
        pytest.skip("openssl command not available to make a test certificate")
    cert, key = tmp_path / "cert.pem", tmp_path / "key.pem"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes", "-days", "1", "-subj",
                    "/CN=cookbook.example.test", "-keyout", str(key), "-out", str(cert)],
                   check=True, capture_output=True, timeout=30)
    context = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
    context.load_cert_chain(cert, key)
    server_names: list[str | None] = []
    context.sni_callback = lambda _sock, name, _ctx: server_names.append(name)
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(1)
    listener.settimeout(5)

    def serve_once() -> None:
        try:
            conn, _ = listener.accept()
            with context.wrap_socket(conn, server_side=True) as tls:
                tls.recv(1)
        except (OSError, ssl.SSLError):
            pass   # the client rejects our self-signed certificate

    thread = threading.Thread(target=serve_once, daemon=True)
    thread.start()
    port = listener.getsockname()[1]
    fake_dns["cookbook.example.test"] = ["127.0.0.1"]
    try:
        with pytest.raises(UnreachableError, match="CERTIFICATE_VERIFY_FAILED|certificate"):
            fetch(f"https://cookbook.example.test:{port}/", FetchLimits(allow_hosts=frozenset({"cookbook.example.test"})))
    finally:
        thread.join(timeout=5)
        listener.close()
    assert server_names == ["cookbook.example.test"]
    assert connections == [("127.0.0.1", port)]
