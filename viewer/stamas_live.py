"""Send a running co-simulation's outputs to the live viewer (``scripts/view --live PORT``).

    from stamas_live import LiveSender
    with LiveSender("ws://127.0.0.1:8765/ws/producer", title="leg walk", columns=names) as tx:
        while t < t_end:
            ...                       # step the FMUs
            tx.frame({"time": t, **outputs})   # FMI variable names -> values

Frames are JSON objects keyed by FMI variable names with a ``time`` entry; the page follows
the newest frame. Loopback only; needs the ``websockets`` package.
"""

from __future__ import annotations

import json
import math
from urllib.parse import urlparse

from websockets.sync.client import connect

LOOPBACK = {"127.0.0.1", "localhost", "::1"}


def _clean(v):
    if isinstance(v, bool):
        return 1.0 if v else 0.0
    x = float(v)
    return x if math.isfinite(x) else None


class LiveSender:
    """A producer connection to the live relay."""

    def __init__(self, url: str, title: str = "live", columns: list[str] | None = None, timeout: float = 10.0):
        host = urlparse(url).hostname
        if host not in LOOPBACK:
            raise ValueError(f"live viewer url {url!r}: host must be loopback ({', '.join(sorted(LOOPBACK))})")
        self._conn = connect(url, open_timeout=timeout, close_timeout=timeout, max_size=2**24)
        self.ws = self._conn.__enter__()
        self.ws.send(json.dumps({"type": "meta", "title": title, "columns": list(columns or [])}))

    def frame(self, values: dict) -> None:
        """Send one frame: {name: value} with a 'time' entry."""
        if "time" not in values:
            raise ValueError("frame: a 'time' entry is required")
        self.ws.send(json.dumps({"type": "frame", "values": {k: _clean(v) for k, v in values.items()}}))

    def frames(self, rows: list[dict]) -> None:
        """Send many frames in one message."""
        for r in rows:
            if "time" not in r:
                raise ValueError("frames: every row needs a 'time' entry")
        self.ws.send(json.dumps({"type": "frames", "rows": [{k: _clean(v) for k, v in r.items()} for r in rows]}))

    def close(self) -> None:
        self._conn.__exit__(None, None, None)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
