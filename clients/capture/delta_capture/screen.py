"""The kiosk screen: a local web page served by ``delta-capture`` while it records, for a
browser in full-screen mode beside the sensor. It shows the live depth (the person tinted),
a figure of the body whose regions fill in as they are seen, the one instruction that matters
now, and Stop and Restart buttons. Standard library only (``http.server``), no external
assets; the page polls ``state`` a few times a second.

``GET /`` the page, ``GET /state`` the guidance as JSON, ``GET /preview.png`` the latest
depth preview, ``POST /control`` ``{"action": "stop" | "restart"}`` (or the form field).
"""

from __future__ import annotations

import io
import json
import math
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any
from urllib.parse import parse_qs, urlsplit

import numpy as np
from PIL import Image

from delta_capture.controls import ACTIONS, Controls

#: Depth preview: every this many pixels; depth shown from near (light) to far (dark).
PREVIEW_STRIDE = 2
PREVIEW_RANGE_M = (0.5, 5.0)
SUBJECT_TINT = np.array([46, 204, 113], np.float32)


def preview_image(depth_m: np.ndarray, subject: np.ndarray | None = None,
                  subject_stride: int = 4) -> np.ndarray:
    """A depth frame (H, W) metres as a grey image (H/2, W/2, 3) uint8, near light and far
    dark, unmeasured black; the subject's pixels (``subject`` (h, w) bool at
    ``subject_stride``) tinted green."""
    depth = np.asarray(depth_m, np.float32)[::PREVIEW_STRIDE, ::PREVIEW_STRIDE]
    near, far = PREVIEW_RANGE_M
    grey = np.where(depth > 0, 40 + 200 * (1 - np.clip((depth - near) / (far - near), 0, 1)),
                    0).astype(np.float32)
    rgb = np.repeat(grey[..., None], 3, axis=2)
    if subject is not None:
        k = max(1, subject_stride // PREVIEW_STRIDE)
        big = np.repeat(np.repeat(subject, k, axis=0), k, axis=1)[:depth.shape[0],
                                                                  :depth.shape[1]]
        h, w = big.shape
        rgb[:h, :w][big] = 0.45 * rgb[:h, :w][big] + 0.55 * SUBJECT_TINT
    return rgb.astype(np.uint8)


def _arc(cx: float, cy: float, r: float, start_deg: float, end_deg: float) -> str:
    """An SVG path of a circle's arc, angles clockwise from the +x axis (screen)."""
    a0, a1 = math.radians(start_deg), math.radians(end_deg)
    x0, y0 = cx + r * math.cos(a0), cy + r * math.sin(a0)
    x1, y1 = cx + r * math.cos(a1), cy + r * math.sin(a1)
    return f"M {x0:.1f} {y0:.1f} A {r} {r} 0 0 1 {x1:.1f} {y1:.1f}"


def _figure() -> str:
    """The coverage figure: the body from the front (head, trunk, arms, legs) and, below it,
    the trunk seen from above with the sensor at the bottom (front, left, back, right)."""
    # Top view: the person faces the sensor (down); their left is on the screen's right.
    arcs = {"front": 90.0, "left": 0.0, "back": 270.0, "right": 180.0}
    labels = {"front": (100, 452), "left": (172, 376), "back": (100, 314),
              "right": (28, 376)}
    ring = "".join(
        f'<path class="region ring" data-region="{name}" d="{_arc(100, 372, 42, c - 42, c + 42)}"/>'
        f'<text x="{labels[name][0]}" y="{labels[name][1]}">{name}</text>'
        for name, c in arcs.items())
    return f"""<svg id="figure" viewBox="0 0 200 460" role="img" aria-label="coverage">
<circle class="region" data-region="head" cx="100" cy="28" r="18"/>
<rect class="region" data-region="trunk" x="74" y="50" width="52" height="92" rx="10"/>
<polygon class="region" data-region="arms" points="72,54 62,54 28,140 38,146"/>
<polygon class="region" data-region="arms" points="128,54 138,54 172,140 162,146"/>
<rect class="region" data-region="legs" x="76" y="146" width="22" height="118" rx="8"/>
<rect class="region" data-region="legs" x="102" y="146" width="22" height="118" rx="8"/>
<ellipse class="outline" cx="100" cy="372" rx="26" ry="17"/>
<rect class="sensor" x="88" y="426" width="24" height="8"/>
{ring}
</svg>"""


PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>Delta capture</title>
<link rel="icon" href="data:,">
<style>
html, body { margin: 0; height: 100%; background: #111; color: #eee;
  font-family: system-ui, sans-serif; overflow: hidden; }
main { display: grid; grid-template-columns: 3fr 1fr; grid-template-rows: auto 1fr auto;
  height: 100vh; gap: 1vh 2vw; padding: 2vh 2vw; box-sizing: border-box; }
#instruction { grid-column: 1 / 3; font-size: 6vh; font-weight: 600; min-height: 8vh;
  text-align: center; }
#preview { width: 100%; height: 100%; object-fit: contain; image-rendering: pixelated;
  background: #000; min-height: 0; }
#figure { width: 100%; height: 100%; min-height: 0; }
.region { fill: #333; stroke: #666; stroke-width: 1.5; transition: fill .3s, stroke .3s; }
.region.ring { fill: none; stroke: #333; stroke-width: 16; }
.outline { fill: none; stroke: #888; stroke-width: 2; }
.sensor { fill: #888; }
#figure text { fill: #aaa; font-size: 12px; text-anchor: middle; }
footer { grid-column: 1 / 3; display: flex; gap: 2vw; align-items: center;
  font-size: 2.5vh; }
button { font-size: 3vh; padding: 1vh 3vw; border-radius: 1vh; border: 0; cursor: pointer; }
#stop { background: #c0392b; color: #fff; }
#restart { background: #2980b9; color: #fff; }
#fullscreen { background: #444; color: #eee; }
#status { margin-left: auto; color: #aaa; }
</style></head>
<body><main>
<div id="instruction">Connecting ...</div>
<img id="preview" alt="live depth" src="preview.png">
__FIGURE__
<footer>
<button id="stop" type="button">Stop</button>
<button id="restart" type="button">Restart</button>
<button id="fullscreen" type="button">Full screen</button>
<span id="status"></span>
</footer>
</main>
<script>
"use strict";
let lastPreview = -1;
function shade(share) {
  const g = [46, 204, 113], base = [51, 51, 51];
  const c = base.map((b, i) => Math.round(b + (g[i] - b) * share));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}
function paint(coverage) {
  const sides = ["front", "left", "back", "right"];
  const shares = Object.assign({}, coverage);
  shares.trunk = sides.reduce((s, k) => s + (coverage[k] || 0), 0) / sides.length;
  for (const el of document.querySelectorAll(".region")) {
    const share = shares[el.dataset.region] || 0;
    el.dataset.share = share.toFixed(2);
    el.classList.toggle("seen", share >= 1);
    if (el.classList.contains("ring")) el.style.stroke = shade(share);
    else el.style.fill = shade(share);
  }
}
async function tick() {
  try {
    const r = await fetch("state", {cache: "no-store"});
    const s = await r.json();
    document.getElementById("instruction").textContent = s.instruction.text;
    document.getElementById("instruction").dataset.code = s.instruction.code;
    paint(s.coverage);
    document.getElementById("status").textContent =
      `${s.phase} \u00b7 ${s.elapsed_s.toFixed(0)} / ${s.limit_s.toFixed(0)} s \u00b7 ` +
      `${s.frames} frames`;
    if (s.preview_seq !== lastPreview && s.preview_seq >= 0) {
      lastPreview = s.preview_seq;
      document.getElementById("preview").src = `preview.png?seq=${s.preview_seq}`;
    }
  } catch (e) {
    document.getElementById("status").textContent = "delta-capture is not answering";
  }
  setTimeout(tick, __POLL_MS__);
}
async function control(action) {
  await fetch("control", {method: "POST", headers: {"Content-Type": "application/json"},
                          body: JSON.stringify({action})});
}
document.getElementById("stop").onclick = () => control("stop");
document.getElementById("restart").onclick = () => control("restart");
document.getElementById("fullscreen").onclick =
  () => document.documentElement.requestFullscreen && document.documentElement.requestFullscreen();
tick();
</script></body></html>
"""


def page(poll_ms: int = 250) -> str:
    return PAGE.replace("__FIGURE__", _figure()).replace("__POLL_MS__", str(poll_ms))


def _blank_png() -> bytes:
    buf = io.BytesIO()
    Image.new("RGB", (16, 12)).save(buf, format="PNG")
    return buf.getvalue()


class KioskScreen:
    """The page served at ``http://host:port/`` (port 0: any free one; see ``url``) in a
    background thread until :meth:`close`. ``publish`` replaces what it shows; Stop and
    Restart go to ``controls``."""

    def __init__(self, controls: Controls, host: str = "127.0.0.1", port: int = 0,
                 poll_ms: int = 250):
        self.controls = controls
        self._lock = threading.Lock()
        self._state: dict[str, Any] = {
            "phase": "starting", "instruction": {"code": "wait", "text": "Please wait ..."},
            "coverage": {}, "counts": {}, "elapsed_s": 0.0, "limit_s": 0.0, "frames": 0,
            "preview_seq": -1}
        self._preview: np.ndarray | None = None
        self._png: tuple[int, bytes] = (-1, _blank_png())
        self._page = page(poll_ms).encode()
        screen = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args: object) -> None:  # quiet: the terminal is the
                pass  # subject's guidance

            def _send(self, status: int, body: bytes, content_type: str) -> None:
                self.send_response(status)
                self.send_header("Content-Type", content_type)
                self.send_header("Content-Length", str(len(body)))
                self.send_header("Cache-Control", "no-store")
                self.end_headers()
                self.wfile.write(body)

            def _json(self, status: int, data: dict) -> None:
                self._send(status, json.dumps(data).encode(), "application/json")

            def do_GET(self) -> None:  # noqa: N802 (http.server's name)
                path = urlsplit(self.path).path
                if path in ("/", "/index.html"):
                    self._send(200, screen._page, "text/html; charset=utf-8")
                elif path == "/state":
                    self._json(200, screen.state())
                elif path == "/preview.png":
                    self._send(200, screen.preview_png(), "image/png")
                else:
                    self._json(404, {"detail": f"no such page: {path}"})

            def do_POST(self) -> None:  # noqa: N802
                if urlsplit(self.path).path != "/control":
                    self._json(404, {"detail": "POST /control only"})
                    return
                length = int(self.headers.get("Content-Length") or 0)
                if length > 4096:
                    self._json(413, {"detail": "request too large"})
                    return
                body = self.rfile.read(length).decode(errors="replace")
                try:
                    if "json" in (self.headers.get("Content-Type") or ""):
                        action = json.loads(body or "{}").get("action")
                    else:
                        action = parse_qs(body).get("action", [None])[0]
                except (ValueError, AttributeError):
                    self._json(400, {"detail": "the body is not JSON"})
                    return
                if action not in ACTIONS:
                    self._json(400, {"detail": f"action must be one of {', '.join(ACTIONS)}, "
                                               f"not {action!r}"})
                    return
                screen.controls.request(action)
                self._json(202, {"action": action})

        self._server = ThreadingHTTPServer((host, port), Handler)
        self._server.daemon_threads = True
        self._thread = threading.Thread(target=self._server.serve_forever, args=(0.1,),
                                        name="delta-capture-screen", daemon=True)
        self._thread.start()

    @property
    def url(self) -> str:
        host, port = self._server.server_address[:2]
        return f"http://{host}:{port}/"

    def publish(self, preview: np.ndarray | None = None, **state: Any) -> None:
        """Show ``state`` (merged into what is shown) and, when given, a new preview image
        (H, W, 3) uint8."""
        with self._lock:
            self._state.update(state)
            if preview is not None:
                self._preview = preview
                self._state["preview_seq"] += 1

    def state(self) -> dict[str, Any]:
        with self._lock:
            return json.loads(json.dumps(self._state))

    def preview_png(self) -> bytes:
        """The latest preview as PNG (encoded once per image, on demand)."""
        with self._lock:
            seq, image = self._state["preview_seq"], self._preview
            if image is None or self._png[0] == seq:
                return self._png[1]
        buf = io.BytesIO()
        Image.fromarray(image).save(buf, format="PNG", compress_level=1)
        with self._lock:
            self._png = (seq, buf.getvalue())
            return self._png[1]

    def close(self) -> None:
        self._server.shutdown()
        self._server.server_close()
        self._thread.join(2.0)

    def __enter__(self) -> KioskScreen:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
