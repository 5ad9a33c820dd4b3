"""The app's web side: a Starlette application serving one hand-written page and a small JSON API.

Routes (every request body and answer is JSON, except the page, its two static files and a download):

``GET /``                   the page (``static/index.html``; ``app.js`` draws the charts as SVG, no CDN)
``GET /api/state``          the open boat: name, sliders, download formats, its ``design`` number
``POST /api/polar``         ``{design, values}`` -> the design's polar, VMG and course times
``POST /api/sensitivity``   ``{design, values}`` -> the tornado's rows (:meth:`Design.sensitivity`)
``POST /api/export``        ``{design, values, format}`` -> the file, as a download
``POST /api/open``          ``{name, text}`` -> a new boat file opened (its errors in the answer)

Anything the user can get wrong (a slider value out of range, a design the loader refuses, a bad
boat file, a malformed request) answers 400 with ``{"error": one line, "field": ...}``; the page
shows the line. An unexpected failure answers 500 with its one line; the server keeps serving.
"""

from __future__ import annotations

import json
import re
import tempfile
import threading
from pathlib import Path

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from vpp.app.design import Design
from vpp.errors import InputError, one_line

STATIC = Path(__file__).parent / "static"
#: the largest request body the API reads (a boat file is limited to far less by the loader) [bytes]
MAX_BODY = 2_000_000


class Sessions:
    """The designs opened in this server, numbered; the page names the one it shows in each request
    (a request for a boat since replaced is refused, not answered for the wrong boat)."""

    def __init__(self, first: Design):
        self._lock = threading.Lock()
        self._designs = {1: first}
        self.current = 1

    def get(self, number) -> Design:
        d = self._designs.get(number) if isinstance(number, int) else None
        if d is None:
            raise InputError(f"design = {str(number)[:20]!r}: not open in this server (another boat was opened); "
                             "reload the page")
        return d

    def open(self, design: Design) -> int:
        with self._lock:
            self.current += 1
            self._designs = {self.current: design}  # only the newest is kept: it is the one on screen
            return self.current


def _error(e: Exception, status: int = 400) -> JSONResponse:
    return JSONResponse({"error": one_line(str(e)), "field": getattr(e, "field", None)}, status_code=status)


async def _body(request: Request) -> dict:
    raw = await request.body()
    if len(raw) > MAX_BODY:
        raise InputError(f"request body of {len(raw):,} bytes: the limit is {MAX_BODY:,}")
    try:
        body = json.loads(raw or b"{}")
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise InputError(f"request body: not JSON ({e})") from None
    if not isinstance(body, dict):
        raise InputError("request body: must be a JSON object")
    return body


def _guarded(handler):
    """The route ``handler(sessions, body)``, its input errors as 400 answers and anything else as 500."""

    async def endpoint(request: Request):
        try:
            return await handler(request.app.state.sessions, await _body(request))
        except InputError as e:
            return _error(e)
        except Exception as e:  # noqa: BLE001 - the server answers every request and keeps serving
            return _error(RuntimeError(f"internal error: {type(e).__name__}: {e}"), 500)

    return endpoint


async def _polar(sessions: Sessions, body: dict):
    d = sessions.get(body.get("design"))
    return JSONResponse(await run_in_threadpool(d.result, body.get("values")))


async def _sensitivity(sessions: Sessions, body: dict):
    d = sessions.get(body.get("design"))
    return JSONResponse(await run_in_threadpool(d.sensitivity, body.get("values")))


async def _export(sessions: Sessions, body: dict):
    d = sessions.get(body.get("design"))
    name, content = await run_in_threadpool(d.export, body.get("values"), body.get("format"))
    return Response(content, media_type="application/octet-stream",
                    headers={"Content-Disposition": f'attachment; filename="{name}"'})


def _open_text(name, text, tws, twa, rule) -> Design:
    """A :class:`Design` of the boat-file ``text`` uploaded as ``name`` (its base name names it in errors)."""
    if not isinstance(text, str):
        raise InputError("text: the boat file's content must be text")
    base = re.sub(r"[^A-Za-z0-9._-]+", "_", Path(str(name or "")).name).strip(".") or "boat.yaml"
    with tempfile.TemporaryDirectory(prefix="vpp-app-") as tmp:
        path = Path(tmp) / base
        path.write_text(text, encoding="utf-8")
        try:
            return Design(path, tws, twa, rule)
        except InputError as e:
            raise InputError(str(e).replace(str(path), base), field=e.field) from None


async def _open(sessions: Sessions, body: dict):
    cfg = sessions.get(sessions.current)
    d = await run_in_threadpool(_open_text, body.get("name"), body.get("text"), cfg.tws, cfg.twa, cfg.compile_rule)
    number = sessions.open(d)
    return JSONResponse({"design": number, **d.state()})


async def _state(request: Request):
    sessions = request.app.state.sessions
    return JSONResponse({"design": sessions.current, **sessions.get(sessions.current).state()})


async def _page(request: Request):
    return FileResponse(STATIC / "index.html", media_type="text/html")


def create_app(design: Design) -> Starlette:
    """The application serving ``design`` (an opened :class:`vpp.app.design.Design`)."""
    app = Starlette(routes=[
        Route("/", _page), Route("/api/state", _state),
        Route("/api/polar", _guarded(_polar), methods=["POST"]),
        Route("/api/sensitivity", _guarded(_sensitivity), methods=["POST"]),
        Route("/api/export", _guarded(_export), methods=["POST"]),
        Route("/api/open", _guarded(_open), methods=["POST"]),
        Mount("/static", StaticFiles(directory=STATIC), name="static"),
    ])
    app.state.sessions = Sessions(design)
    return app
