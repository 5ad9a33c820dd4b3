"""Regenerate the README's screenshots in ``docs/images/`` (``make docs-images``).

- ``YD-41.png``: ``vpp polar configs/yd41.yaml --format png`` (the polar and the sail-crossover chart).
- ``app.png``: the design app (``vpp app configs/yd41.yaml``) in Debian's chromium, driven by
  Playwright (the ``app`` and ``app-test`` extras), after the P slider was dragged to the right:
  the moved design drawn over the file's. Needs ``/usr/bin/chromium`` (``make docs-images`` installs
  what is missing, as ``make test-browser`` does).

Run from the project root: ``.venv/bin/python docs/make_images.py [--only polar|app]``.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "images"
BOAT = ROOT / "configs" / "yd41.yaml"


def polar_image() -> Path:
    """The YD-41's polar PNG, written by ``vpp polar`` itself into :data:`OUT`."""
    subprocess.run([sys.executable, "-m", "vpp.cli", "polar", str(BOAT), "--format", "png", "--out", str(OUT),
                    "--quiet"], check=True, cwd=ROOT)
    return OUT / "YD-41.png"


def app_image() -> Path:
    """A screenshot of the app serving the YD-41 after the P slider was dragged to 85 % of its track."""
    sys.path.insert(0, str(ROOT))
    from playwright.sync_api import sync_playwright

    from tests.app.conftest import CHROMIUM, LiveServer
    from tests.app.test_browser import SOLVED_NEW, drag_slider
    from vpp.app.design import Design
    from vpp.app.server import create_app

    design = Design(BOAT, compile_rule="auto")
    path = OUT / "app.png"
    with LiveServer(create_app(design)) as server, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM)
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        page.goto(server.url + "/")
        page.wait_for_function("document.getElementById('status').dataset.state === 'ready'", timeout=300_000)
        drag_slider(page, "rig.P", 0.85)
        page.wait_for_function(SOLVED_NEW, arg="base", timeout=300_000)
        page.screenshot(path=str(path), full_page=True)
        browser.close()
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", choices=("polar", "app"), default=None)
    args = ap.parse_args(argv)
    OUT.mkdir(parents=True, exist_ok=True)
    makers = {"polar": polar_image, "app": app_image}
    for name, make in makers.items():
        if args.only in (None, name):
            print(f"wrote {make().relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
