"""The importer's errors: every bad input ends in one of these, with a message naming the cause.

Callers (CLI, API, jobs) catch ``ImporterError`` and show ``str(err)``; the subclasses let them
choose a status code (e.g. ``UnsafeURLError`` -> 400, ``UnreachableError`` -> 502).
"""
from __future__ import annotations


class ImporterError(Exception):
    """Base class of everything the importer raises on bad input."""


# --- fetching ---------------------------------------------------------------------------


class FetchError(ImporterError):
    """The how-to page could not be fetched."""


class UnsafeURLError(FetchError):
    """The URL's scheme is not http/https, or its host resolves to a non-public address."""


class FetchTimeoutError(FetchError):
    """Connecting to or reading from the server took longer than the configured timeout."""


class FetchTooLargeError(FetchError):
    """The response body is larger than the configured size cap."""


class TooManyRedirectsError(FetchError):
    """The server redirected more times than the configured redirect cap."""


class BadContentTypeError(FetchError):
    """The response is not HTML/XHTML/plain text."""


class HTTPStatusError(FetchError):
    """The server answered with an error (or unexpected) HTTP status."""

    def __init__(self, message: str, status: int) -> None:
        super().__init__(message)
        self.status = status


class UnreachableError(FetchError):
    """The host could not be resolved or connected to, or the connection broke."""


# --- extraction -------------------------------------------------------------------------


class ExtractionError(ImporterError):
    """No how-to steps could be read from the document."""


class EmptyDocumentError(ExtractionError):
    """The document is empty or contains only whitespace/markup without text."""


class NoStepsError(ExtractionError):
    """The document has text but nothing that looks like a list of steps."""


class NotTextError(ExtractionError):
    """The document is binary data (NUL bytes, control characters), not text or HTML."""


# --- language ---------------------------------------------------------------------------


class NoInstructionsError(ImporterError):
    """The steps contain no English imperative instruction ("no English instruction found in ...")."""
