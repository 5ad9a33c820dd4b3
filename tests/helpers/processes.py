"""Waiting for a command's worker processes before a signal is sent to it."""

from __future__ import annotations

import time


def wait_for_workers(p, proc, n: int = 2, timeout: float = 60.0) -> list:
    """The descendants of ``proc`` (a psutil.Process of the Popen ``p``) once there are ``n`` of them;
    fails if the command finished or did not start them within ``timeout`` seconds."""
    kids: list = []
    deadline = time.time() + timeout
    while time.time() < deadline and len(kids) < n and p.poll() is None:
        time.sleep(0.1)
        kids = proc.children(recursive=True)
    assert len(kids) >= n, "the command finished or never started its workers"
    return kids
