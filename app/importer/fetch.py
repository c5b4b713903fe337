"""Fetch a how-to page over HTTP(S) without letting the URL reach into our own network.

Why it is built this way:

* **SSRF guard on every hop.**  Redirects are followed by hand, so each ``Location`` is resolved
  and vetted exactly like the first URL: a public page must not bounce us to
  ``http://169.254.169.254/`` or ``http://10.0.0.5/admin``.
* **No DNS rebinding window.**  The host is resolved once with ``socket.getaddrinfo``; the
  addresses are checked; then the request is sent *to that checked IP* (the URL's host is
  replaced by the IP) while the ``Host`` header and the TLS SNI / certificate check keep the
  original name (httpcore's ``sni_hostname`` request extension).  A second, different DNS answer
  can therefore never be used for the connection.
* **Caps that don't trust the server.**  The body is streamed and reading stops one chunk past
  ``max_bytes`` (``Content-Length`` is only used to refuse early); decompressed bytes are
  counted, so a gzip bomb hits the cap too.  Environment proxies are ignored (``trust_env=False``),
  since a proxy would connect to a name we never vetted.

The caller passes ``FetchLimits`` (the service builds it from ``COGITO_FETCH_*`` settings); this
module never reads settings itself.
"""
from __future__ import annotations

import codecs
import ipaddress
import re
import socket
import time
from dataclasses import dataclass, field

import httpx

from app.importer.errors import (
    BadContentTypeError,
    FetchTimeoutError,
    FetchTooLargeError,
    HTTPStatusError,
    TooManyRedirectsError,
    UnreachableError,
    UnsafeURLError,
)

ALLOWED_CONTENT_TYPES = frozenset({"text/html", "application/xhtml+xml", "text/plain"})
_REDIRECT_STATUSES = frozenset({301, 302, 303, 307, 308})
_USER_AGENT = "cogito-importer/0.1 (+https://example.invalid/cogito)"
_META_CHARSET = re.compile(rb"""<meta[^>]+charset\s*=\s*["']?\s*([A-Za-z0-9._:-]+)""", re.I)

IPAddress = ipaddress.IPv4Address | ipaddress.IPv6Address


@dataclass(frozen=True)
class FetchLimits:
    """Timeouts (seconds), size and redirect caps, and hosts exempt from the address guard."""

    connect_timeout: float = 5.0
    read_timeout: float = 15.0
    max_bytes: int = 5_000_000
    max_redirects: int = 5
    allow_hosts: frozenset[str] = field(default_factory=frozenset)
    total_timeout: float = 60.0   # a server dripping one byte per read_timeout still ends here


@dataclass(frozen=True)
class FetchedPage:
    url: str            # the URL asked for
    final_url: str      # after redirects
    status: int
    content_type: str   # media type only, lower case ("text/html")
    text: str           # decoded body


def _forbidden_reason(ip: IPAddress) -> str | None:
    """Name the class of a non-public address, or None for a public one."""
    if isinstance(ip, ipaddress.IPv6Address) and ip.ipv4_mapped is not None:
        reason = _forbidden_reason(ip.ipv4_mapped)
        return f"IPv4-mapped {reason}" if reason else None
    for attr, name in (
        ("is_unspecified", "unspecified"),
        ("is_loopback", "loopback"),
        ("is_link_local", "link-local"),
        ("is_multicast", "multicast"),
        ("is_reserved", "reserved"),
        ("is_private", "private"),
    ):
        if getattr(ip, attr):
            return name
    if not ip.is_global:  # e.g. 100.64.0.0/10 carrier-grade NAT
        return "non-global"
    return None


def resolve_and_check(host: str, port: int, allow_hosts: frozenset[str] = frozenset()) -> list[str]:
    """Resolve ``host`` and return its addresses, refusing any non-public one.

    Every address of the answer must be public: if one is private the name is refused, because we
    cannot know which one a later resolution would pick.  Hosts in ``allow_hosts`` (compared in
    lower case, names or IP literals) skip the address check but are still resolved here.
    """
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except (socket.gaierror, UnicodeError) as exc:
        raise UnreachableError(f"cannot resolve host {host!r}: {exc}") from exc
    addresses: list[str] = []
    for _family, _type, _proto, _canon, sockaddr in infos:
        ip = ipaddress.ip_address(str(sockaddr[0]).split("%", 1)[0])
        if str(ip) not in addresses:
            addresses.append(str(ip))
    if not addresses:
        raise UnreachableError(f"host {host!r} has no address")
    if host.lower().strip("[]") in allow_hosts:
        return addresses
    for address in addresses:
        reason = _forbidden_reason(ipaddress.ip_address(address))
        if reason:
            raise UnsafeURLError(
                f"refusing to fetch {host!r}: it resolves to the {reason} address {address} "
                "(add the host to COGITO_FETCH_ALLOW_HOSTS to allow it)"
            )
    return addresses


def _parse_url(url: str) -> httpx.URL:
    try:
        parsed = httpx.URL(url)
    except (httpx.InvalidURL, TypeError, ValueError) as exc:
        raise UnsafeURLError(f"not a valid URL: {url!r} ({exc})") from exc
    if parsed.scheme not in ("http", "https"):
        raise UnsafeURLError(f"only http and https URLs can be fetched, not {parsed.scheme or 'no'} scheme: {url!r}")
    if not parsed.host:
        raise UnsafeURLError(f"URL has no host: {url!r}")
    return parsed


def _media_type(header: str) -> tuple[str, str | None]:
    """``'text/html; charset=UTF-8'`` -> ``('text/html', 'UTF-8')``."""
    parts = [p.strip() for p in header.split(";")]
    charset = None
    for p in parts[1:]:
        key, _, value = p.partition("=")
        if key.strip().lower() == "charset" and value:
            charset = value.strip().strip("\"'")
    return parts[0].lower(), charset


def _decode(body: bytes, charset: str | None) -> str:
    """Decode with the header charset, a BOM, a ``<meta charset>``, else UTF-8 (never raises)."""
    for bom, name in ((codecs.BOM_UTF8, "utf-8-sig"), (codecs.BOM_UTF16_LE, "utf-16"), (codecs.BOM_UTF16_BE, "utf-16")):
        if body.startswith(bom):
            return body.decode(name, errors="replace")
    candidates = [charset]
    match = _META_CHARSET.search(body[:4096])
    if match:
        candidates.append(match.group(1).decode("ascii", "ignore"))
    for name in candidates:
        if not name:
            continue
        try:
            return body.decode(codecs.lookup(name).name, errors="replace")
        except LookupError:
            continue
    return body.decode("utf-8", errors="replace")


def _send_pinned(client: httpx.Client, url: httpx.URL, addresses: list[str]) -> httpx.Response:
    """Send GET ``url`` to the first vetted address that accepts, keeping Host and SNI."""
    host_header = url.netloc.decode("ascii").rsplit("@", 1)[-1]
    last_error: Exception | None = None
    for address in addresses:
        request = client.build_request(
            "GET",
            url.copy_with(host=address),
            headers={"Host": host_header},
            extensions={"sni_hostname": url.raw_host.decode("ascii")} if url.scheme == "https" else {},
        )
        try:
            return client.send(request, stream=True)
        except httpx.ConnectError as exc:
            last_error = exc
    raise UnreachableError(f"cannot connect to {url.host!r} ({', '.join(addresses)}): {last_error}")


def _read_capped(response: httpx.Response, limits: FetchLimits, deadline: float, url: str) -> bytes:
    declared = response.headers.get("content-length", "")
    if declared.isdigit() and int(declared) > limits.max_bytes:
        raise FetchTooLargeError(
            f"{url} is {int(declared)} bytes, more than the limit of {limits.max_bytes} bytes"
        )
    chunks: list[bytes] = []
    size = 0
    for chunk in response.iter_bytes():
        size += len(chunk)
        if size > limits.max_bytes:
            raise FetchTooLargeError(f"{url} is larger than the limit of {limits.max_bytes} bytes")
        if time.monotonic() > deadline:
            raise FetchTimeoutError(f"{url} took longer than {limits.total_timeout} s to download")
        chunks.append(chunk)
    return b"".join(chunks)


def fetch(url: str, limits: FetchLimits = FetchLimits()) -> FetchedPage:
    """GET a how-to page, vetting every hop; raise a ``FetchError`` subclass on any problem."""
    current = _parse_url(url)
    allow = frozenset(h.lower() for h in limits.allow_hosts)
    timeout = httpx.Timeout(
        connect=limits.connect_timeout, read=limits.read_timeout,
        write=limits.read_timeout, pool=limits.connect_timeout,
    )
    deadline = time.monotonic() + limits.total_timeout
    headers = {"User-Agent": _USER_AGENT, "Accept": "text/html,application/xhtml+xml,text/plain;q=0.9"}
    with httpx.Client(timeout=timeout, follow_redirects=False, trust_env=False, headers=headers) as client:
        for hop in range(limits.max_redirects + 1):
            host = current.raw_host.decode("ascii")     # IDNA-encoded, brackets stripped
            addresses = resolve_and_check(host, current.port or (443 if current.scheme == "https" else 80), allow)
            try:
                response = _send_pinned(client, current, addresses)
                try:
                    if response.status_code in _REDIRECT_STATUSES and "location" in response.headers:
                        location = response.headers["location"]
                        if hop == limits.max_redirects:
                            raise TooManyRedirectsError(
                                f"{url} redirected more than {limits.max_redirects} times (last to {location})"
                            )
                        current = _parse_url(str(current.join(location)))
                        continue
                    return _finish(url, current, response, limits, deadline)
                finally:
                    response.close()
            except httpx.TimeoutException as exc:
                raise FetchTimeoutError(f"timed out fetching {current} ({type(exc).__name__})") from exc
            except (httpx.TransportError, httpx.DecodingError) as exc:
                raise UnreachableError(f"connection to {current.host!r} failed: {exc}") from exc
    raise AssertionError("unreachable")  # pragma: no cover - the loop returns or raises


def _finish(
    url: str, final: httpx.URL, response: httpx.Response, limits: FetchLimits, deadline: float
) -> FetchedPage:
    if not 200 <= response.status_code < 300:
        raise HTTPStatusError(
            f"{final} answered HTTP {response.status_code} {response.reason_phrase}".rstrip(),
            response.status_code,
        )
    media_type, charset = _media_type(response.headers.get("content-type", ""))
    if media_type not in ALLOWED_CONTENT_TYPES:
        raise BadContentTypeError(
            f"{final} is {media_type or 'of no declared type'}, not a web page "
            f"(expected one of {', '.join(sorted(ALLOWED_CONTENT_TYPES))})"
        )
    body = _read_capped(response, limits, deadline, str(final))
    return FetchedPage(
        url=url, final_url=str(final), status=response.status_code,
        content_type=media_type, text=_decode(body, charset),
    )
