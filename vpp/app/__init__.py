"""``vpp app``: a local design app in the browser, over the public Python API only.

:mod:`vpp.app.sliders` (which boat-file numbers move, and their ranges), :mod:`vpp.app.design` (a
session: the designs' polars, course times, sensitivities and downloads; no web framework),
:mod:`vpp.app.server` (the Starlette application and the page in ``static/``). The web parts need
the optional extra ``vpp-yacht[app]``; see docs/APP.md.
"""
