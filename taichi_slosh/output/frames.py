"""Frames of a run in the lab frame, and their video.

    rec = FrameRecorder(sim.case, "out", rate=25.0, field="pressure")   # after the Simulation
    rec.maybe_record(sim)                     # once before the run: the t = 0 frame
    sim.run(progress=lambda s: rec.maybe_record(s))
    rec.close()
    encode_video(rec.frames_dir, "out/pitch.mp4", fps=25)

Two renderers draw the same picture: GGUI offscreen (`ti.ui.Window(show_window=False)`,
software Vulkan is enough) and a fallback that needs no Vulkan (numpy discs for the
particles, Pillow for lines, text and the colour bar). backend="auto" takes GGUI and falls
back when its window cannot be made. Nothing here is imported by the solver: rendering
costs nothing unless a FrameRecorder is made.
"""
from __future__ import annotations

import contextlib
import math
import os
import shutil
import tempfile
import time
import weakref
from pathlib import Path
from typing import Optional

import numpy as np

from ..kinematics import kinematics, tank_to_lab

FIELDS = ("pressure", "speed", "fluid")
BACKENDS = ("auto", "ggui", "fallback")
FRAME_PIXELS = (32, 8192)   # allowed width and height

BACKGROUND = (255, 255, 255)
FLUID_COLOUR = (40, 110, 205)
WALL_PARTICLE_COLOUR = (150, 150, 150)
WALL_COLOUR = (35, 35, 35)
BAFFLE_COLOUR = (80, 80, 80)
COLOURMAPS = {"pressure": "jet", "speed": "viridis"}


# --------------------------------------------------------------------------------------
# geometry: lab-frame view box and the pixel mapping

def _view_box(case) -> tuple[float, float, float, float]:
    """Lab-frame box holding the tank over its whole motion (all angles within the pitch
    amplitude, all surge offsets within the surge amplitude), with the wall particles."""
    from ..settings import wall_rows
    L, H = case.tank.length, case.tank.height
    w = (wall_rows(case.h_factor) + 0.5) * case.numerics.dx
    corners = np.array([[-w, -w], [L + w, -w], [L + w, H + w], [-w, H + w]])
    centre = np.asarray(case.motion.centre, float)
    a = abs(case.motion.pitch.amplitude) if case.motion.pitch is not None else 0.0
    s = abs(case.motion.surge.amplitude) if case.motion.surge is not None else 0.0
    pts = []
    for th in np.linspace(-a, a, 41) if a > 0 else [0.0]:
        c, sn = math.cos(th), math.sin(th)
        pts.append(centre + (corners - centre) @ np.array([[c, -sn], [sn, c]]).T)
    pts = np.concatenate(pts)
    x0, y0 = pts.min(axis=0)
    x1, y1 = pts.max(axis=0)
    x0, x1 = x0 - s, x1 + s
    pad = 0.02 * max(x1 - x0, y1 - y0)
    return x0 - pad, x1 + pad, y0 - pad, y1 + pad


class _Layout:
    """Pixel layout: a top band for the time, a side panel for the colour bar or legend,
    the lab-frame view fitted with equal scales in the rest. Pixel coordinates are
    (column, row) with rows from the top; pixel centres at integer + 0.5."""

    def __init__(self, case, size):
        self.width, self.height = W, H = size
        self.panel = int(min(170, max(70, 0.14 * W)))
        self.band = int(min(48, max(16, 0.075 * H)))
        margin = max(3, int(0.025 * min(W, H)))
        x0, x1, y0, y1 = self.box = _view_box(case)
        avail_w = W - self.panel - 2 * margin
        avail_h = H - self.band - 2 * margin
        if avail_w < 8 or avail_h < 8:
            raise ValueError(f"frame size {W}x{H} is too small to draw the tank")
        self.scale = min(avail_w / (x1 - x0), avail_h / (y1 - y0))  # px per m
        used_w, used_h = self.scale * (x1 - x0), self.scale * (y1 - y0)
        self.left = margin + 0.5 * (avail_w - used_w)
        self.top = self.band + margin + 0.5 * (avail_h - used_h)

    def to_pixels(self, lab: np.ndarray) -> np.ndarray:
        lab = np.asarray(lab, float)
        x0, _, _, y1 = self.box
        return np.column_stack([self.left + (lab[:, 0] - x0) * self.scale,
                                self.top + (y1 - lab[:, 1]) * self.scale])


# --------------------------------------------------------------------------------------
# renderers: both take a scene in pixel coordinates and return an (H, W, 3) uint8 image

class _Scene:
    __slots__ = ("points", "colours", "radius", "segments", "line_width", "polygons")

    def __init__(self, points, colours, radius, segments, line_width, polygons):
        self.points = points          # (N, 2) float pixels
        self.colours = colours        # (N, 3) uint8
        self.radius = radius          # px
        self.segments = segments      # (K, 2, 2) float pixels
        self.line_width = line_width  # px
        self.polygons = polygons      # list of (4, 2) float pixels, filled


def _square_offsets(radius: float) -> np.ndarray:
    k = int(math.ceil(max(radius, 0.5))) + 1
    dy, dx = np.mgrid[-k:k + 1, -k:k + 1]
    return np.column_stack([dx.ravel(), dy.ravel()])


class _RasterRenderer:
    """No Vulkan, no Taichi: particles splatted as discs with numpy, lines with Pillow."""
    name = "fallback"

    def __init__(self, size):
        self.width, self.height = size
        self._offsets = {}

    def draw(self, scene: _Scene) -> np.ndarray:
        from PIL import Image, ImageDraw
        W, H = self.width, self.height
        img = np.empty((H, W, 3), np.uint8)
        img[...] = BACKGROUND
        if len(scene.points):
            # every pixel whose centre lies within the radius of a particle's centre
            r = max(scene.radius, 0.5)
            key = round(r, 3)
            off = self._offsets.get(key)
            if off is None:
                off = self._offsets[key] = _square_offsets(r)
            base = np.floor(scene.points).astype(np.int64)
            cols = base[:, None, 0] + off[None, :, 0]
            rows = base[:, None, 1] + off[None, :, 1]
            d2 = ((cols + 0.5 - scene.points[:, None, 0]) ** 2
                  + (rows + 0.5 - scene.points[:, None, 1]) ** 2)
            hit = (d2 <= r * r) & (cols >= 0) & (cols < W) & (rows >= 0) & (rows < H)
            which = np.nonzero(hit)[0]
            img[rows[hit], cols[hit]] = scene.colours[which]
        pil = Image.fromarray(img)
        d = ImageDraw.Draw(pil)
        for poly in scene.polygons:
            d.polygon([tuple(p) for p in poly], fill=BAFFLE_COLOUR)
        w = max(1, int(round(scene.line_width)))
        for a, b in scene.segments:
            d.line([tuple(a), tuple(b)], fill=WALL_COLOUR, width=w)
            # round the joints so the tank's corners close
            r = w / 2.0
            for p in (a, b):
                d.ellipse([p[0] - r, p[1] - r, p[0] + r, p[1] + r], fill=WALL_COLOUR)
        return np.asarray(pil)

    def close(self):
        pass


@contextlib.contextmanager
def _cwd(path):
    old = os.getcwd()
    os.chdir(path)
    try:
        yield
    finally:
        os.chdir(old)


def _quiet_taichi():
    """GGUI's staging kernels warn 'f32 <- f64' under default_fp=f64; hush them while GGUI draws."""
    import taichi as ti
    levels = ["trace", "debug", "info", "warn", "error", "critical"]
    current = next((lv for lv in levels if ti._logging.is_logging_effective(lv)), "info")

    @contextlib.contextmanager
    def quiet():
        ti.set_logging_level(ti.ERROR)
        try:
            yield
        finally:
            ti.set_logging_level(current)
    return quiet()


def _destroy_window(window, tmpdir):
    try:
        with _cwd(tmpdir):          # ImGui writes imgui.ini into the CWD on destroy
            window.destroy()
    except Exception:
        pass
    shutil.rmtree(tmpdir, ignore_errors=True)


class _GGUIRenderer:
    """GGUI, offscreen by default. The window lives in a private temporary CWD, so that
    ImGui's imgui.ini never lands in the user's directory."""
    name = "ggui"

    def __init__(self, size, precision="f64", show_window=False, title="taichi_slosh"):
        from ..runtime import ensure_taichi
        ensure_taichi(precision)
        import taichi as ti
        self.ti = ti
        self.width, self.height = size
        self._tmp = tempfile.mkdtemp(prefix="taichi_slosh_ggui_")
        try:
            with _cwd(self._tmp):
                self.window = ti.ui.Window(title, tuple(size), show_window=show_window)
        except BaseException:
            shutil.rmtree(self._tmp, ignore_errors=True)
            raise
        self.canvas = self.window.get_canvas()
        self._finalizer = weakref.finalize(self, _destroy_window, self.window, self._tmp)
        self._fields = {}

    def cwd(self):
        """Run GGUI calls in the private CWD (ImGui may write imgui.ini there)."""
        return _cwd(self._tmp)

    def _field(self, key, n, dim):
        """A Taichi f32 vector field of n entries, kept between frames (GGUI compiles its
        staging kernels per field, so a field is made once per key and size)."""
        ti = self.ti
        f = self._fields.get((key, n))
        if f is None:
            f = self._fields[(key, n)] = ti.Vector.field(dim, ti.f32, shape=max(n, 1))
        return f

    def _normalised(self, px):
        """Pixel (column, row) to GGUI's [0, 1]^2 with y up."""
        px = np.asarray(px, float).reshape(-1, 2)
        return np.column_stack([px[:, 0] / self.width, 1.0 - px[:, 1] / self.height]).astype(np.float32)

    def paint(self, scene: _Scene) -> None:
        """Issue the canvas commands for a scene (shown by window.show() or read back)."""
        H = self.height
        with _quiet_taichi(), self.cwd():
            c = self.canvas
            c.set_background_color(tuple(v / 255.0 for v in BACKGROUND))
            n = len(scene.points)
            if n:
                pos = self._field("points", n, 2)
                col = self._field("colours", n, 3)
                pos.from_numpy(self._normalised(scene.points))
                col.from_numpy(scene.colours.astype(np.float32) / 255.0)
                # GGUI circle radii are in units of the window height
                c.circles(pos, radius=max(scene.radius, 0.5) / H, per_vertex_color=col)
            if scene.polygons:
                tris = np.concatenate([np.asarray(p)[[0, 1, 2, 0, 2, 3]] for p in scene.polygons])
                tv = self._field("triangles", len(tris), 2)
                tv.from_numpy(self._normalised(tris))
                c.triangles(tv, color=tuple(v / 255.0 for v in BAFFLE_COLOUR))
            if len(scene.segments):
                seg = self._normalised(np.asarray(scene.segments).reshape(-1, 2))
                lv = self._field("segments", len(seg), 2)
                lv.from_numpy(seg)
                width = max(scene.line_width, 1.0)
                c.lines(lv, width=width / H, color=tuple(v / 255.0 for v in WALL_COLOUR))
                # round joints, as in the fallback
                c.circles(lv, radius=width / 2 / H, color=tuple(v / 255.0 for v in WALL_COLOUR))

    def draw(self, scene: _Scene) -> np.ndarray:
        self.paint(scene)
        with self.cwd():
            buf = self.window.get_image_buffer_as_numpy()   # (W, H, 4) float, y up
        img = np.flipud(np.transpose(buf[:, :, :3], (1, 0, 2)))
        return np.ascontiguousarray(np.clip(img * 255.0 + 0.5, 0, 255).astype(np.uint8))

    def close(self):
        self._fields.clear()
        self._finalizer()


# --------------------------------------------------------------------------------------
# annotation: time, colour bar or legend (Pillow, shared by both renderers)

def _font(size: int):
    from PIL import ImageFont
    try:
        import matplotlib
        path = os.path.join(matplotlib.get_data_path(), "fonts", "ttf", "DejaVuSans.ttf")
        return ImageFont.truetype(path, size)
    except Exception:
        try:
            return ImageFont.load_default(size)
        except TypeError:  # Pillow < 10.1
            return ImageFont.load_default()


def _format_tick(v: float, span: float) -> str:
    if span <= 0:
        return f"{v:.3g}"
    digits = max(0, -int(math.floor(math.log10(span / 5.0))))
    return f"{v:.{min(digits, 4)}f}"


class FrameRecorder:
    """Writes `out_dir/frames/frame_00000.png, ...` every 1/rate simulated seconds.

    case:    the Case (its tank, baffles and motion place the picture in the lab frame)
    field:   particle colours: "pressure" (Pa), "speed" (|v| relative to the tank, m/s),
             or "fluid" (fluid particles blue, wall particles grey)
    size:    (width, height) in pixels
    backend: "auto" (GGUI, else the fallback), "ggui" (fails without Vulkan), "fallback"
    vrange:  fixed colour range (lo, hi) in SI; default pressure 0 .. 1.2 rho g depth,
             speed 0 .. the largest speed seen so far (never shrinking)

    Make it after the Simulation (GGUI needs Taichi initialised, and a later ti.init would
    invalidate its window). `backend_name` says which renderer is in use ("ggui" or
    "fallback"); `backend_error` why GGUI was not, under "auto". Frames left in
    out_dir/frames by an earlier run are deleted, so a video holds this run's only.
    """

    def __init__(self, case, out_dir, rate: float = 25.0, field: str = "pressure",
                 size=(960, 540), backend: str = "auto", vrange=None):
        if field not in FIELDS:
            raise ValueError(f"field: must be one of {', '.join(FIELDS)}, got {field!r}")
        if backend not in BACKENDS:
            raise ValueError(f"backend: must be one of {', '.join(BACKENDS)}, got {backend!r}")
        if not (isinstance(rate, (int, float)) and rate > 0 and math.isfinite(rate)):
            raise ValueError(f"rate: must be a positive number of frames per simulated second, got {rate!r}")
        size = tuple(int(v) for v in size)
        lo, hi = FRAME_PIXELS
        if len(size) != 2 or min(size) < lo or max(size) > hi:
            raise ValueError(f"size: (width, height) in {lo}..{hi} pixels, got {size!r}")
        self.case = case
        self.rate = float(rate)
        self.field = field
        self.size = size
        self.out_dir = Path(out_dir).resolve()
        self.frames_dir = self.out_dir / "frames"
        self.frames_dir.mkdir(parents=True, exist_ok=True)
        for old in self.frames_dir.glob("frame_*.png"):   # a new run: no stale frames in the video
            old.unlink()
        self.layout = _Layout(case, size)
        self.vrange = tuple(vrange) if vrange is not None else None
        self._speed_max = 1e-2
        self.frame_count = 0
        self.frame_times: list[float] = []
        self.render_time = 0.0        # s spent rendering and writing frames
        self._next_t = 0.0
        self._walls = None
        self.backend_error: Optional[str] = None
        self._renderer = None
        if backend in ("auto", "ggui"):
            try:
                self._renderer = _GGUIRenderer(size, case.numerics.precision)
            except Exception as err:  # no Vulkan, no GGUI in this build, ...
                if backend == "ggui":
                    raise RuntimeError(f"GGUI offscreen rendering is not available: {err}") from err
                self.backend_error = f"{type(err).__name__}: {err}"
        if self._renderer is None:
            self._renderer = _RasterRenderer(size)
        self.backend_name = self._renderer.name
        self._font = _font(max(9, int(round(0.032 * size[1]))))
        self._small = _font(max(8, int(round(0.026 * size[1]))))

    # ------------------------------------------------------------------ recording
    def maybe_record(self, sim, event=None) -> Optional[Path]:
        """Write a frame if sim.t has reached the next frame time; else return at once.
        Also usable as a Simulation listener, f(sim, event)."""
        if sim.t < self._next_t - 1e-9:
            self._ask_stop(sim)
            return None
        return self.record(sim)

    def _ask_stop(self, sim):
        """A launch takes several steps: have the next one end at the next frame time."""
        if hasattr(sim, "stop_by"):
            sim.stop_by(self._next_t)

    def record(self, sim) -> Path:
        """Write the next frame now, whatever the time."""
        path = self.frames_dir / f"frame_{self.frame_count:05d}.png"
        t = float(sim.t)
        self.render(sim, t, path)
        self.frame_times.append(t)
        self.frame_count += 1
        self._next_t = (math.floor(t * self.rate + 1e-6) + 1) / self.rate
        self._ask_stop(sim)
        return path

    # ------------------------------------------------------------------ drawing
    def _data(self, source):
        """Positions, field values and wall particles (tank frame) from a Simulation or a
        mapping with "position" and, as the field needs, "pressure", "velocity", "walls"."""
        if isinstance(source, dict) or not hasattr(source, "positions"):
            get = source.get if hasattr(source, "get") else (lambda k, d=None: source[k] if k in source else d)
            pos = np.asarray(get("position"), float).reshape(-1, 2)
            pres = get("pressure")
            vel = get("velocity")
            walls = get("walls")
            if self.field == "pressure" and pres is None:
                raise ValueError("render: field 'pressure' needs source['pressure']")
            if self.field == "speed" and vel is None:
                raise ValueError("render: field 'speed' needs source['velocity']")
            values = (np.asarray(pres, float) if self.field == "pressure" else
                      np.linalg.norm(np.asarray(vel, float).reshape(-1, 2), axis=1)
                      if self.field == "speed" else None)
            walls = None if walls is None else np.asarray(walls, float).reshape(-1, 2)
            return pos, values, walls
        pos = source.positions()
        values = (source.pressures() if self.field == "pressure" else
                  np.linalg.norm(source.velocities(), axis=1) if self.field == "speed" else None)
        walls = None
        if self.field == "fluid":
            if self._walls is None:
                self._walls = np.asarray(source.wall_positions()[0], float)
            walls = self._walls
        return pos, values, walls

    def _range(self, values):
        if self.vrange is not None:
            return self.vrange
        if self.field == "pressure":
            depth = max(b.height + abs(b.wave_amplitude) for b in self.case.fluid_blocks)
            return 0.0, 1.2 * self.case.fluid.density * self.case.fluid.gravity * depth
        finite = values[np.isfinite(values)] if values is not None and len(values) else np.zeros(1)
        self._speed_max = max(self._speed_max, float(finite.max(initial=0.0)))
        return 0.0, self._speed_max

    def _lut(self):
        lut = getattr(self, "_lut_cache", None)
        if lut is None:
            from matplotlib import colormaps
            lut = (colormaps[COLOURMAPS[self.field]](np.linspace(0, 1, 256))[:, :3] * 255 + 0.5).astype(np.uint8)
            self._lut_cache = lut
        return lut

    def to_pixels(self, points, t: float) -> np.ndarray:
        """Pixel (column, row) of tank-frame points at time t: for tests and overlays."""
        return self.layout.to_pixels(tank_to_lab(self.case, np.asarray(points, float).reshape(-1, 2), t))

    def _scene(self, pos, values, walls, t):
        case, lay = self.case, self.layout
        px = self.to_pixels(pos, t)
        if self.field == "fluid":
            colours = np.tile(np.array(FLUID_COLOUR, np.uint8), (len(px), 1))
            if walls is not None and len(walls):
                px = np.concatenate([self.to_pixels(walls, t), px])
                colours = np.concatenate([np.tile(np.array(WALL_PARTICLE_COLOUR, np.uint8), (len(walls), 1)), colours])
            rng = None
        else:
            lo, hi = rng = self._range(values)
            u = (np.nan_to_num(values, nan=lo) - lo) / (hi - lo if hi > lo else 1.0)
            colours = self._lut()[np.clip((u * 255).astype(np.int64), 0, 255)]
        # discs overlapping their neighbours' diagonals, so a still fluid is drawn solid
        radius = max(1.0, 0.7 * case.numerics.dx * lay.scale)
        L, Ht = case.tank.length, case.tank.height
        corners = np.array([[0, 0], [L, 0], [L, Ht], [0, Ht]], float)
        edges = [(corners[i], corners[(i + 1) % 4]) for i in range(4)]
        polygons = []
        for b in case.baffles:
            if b.thickness * lay.scale < 2.0:   # thinner than a line: draw it as one
                edges.append((np.array([b.x, 0.0]), np.array([b.x, b.height])))
            else:
                h = b.thickness / 2
                polygons.append(self.to_pixels([[b.x - h, 0], [b.x + h, 0], [b.x + h, b.height], [b.x - h, b.height]], t))
        seg = self.to_pixels(np.concatenate([np.array(e) for e in edges]), t).reshape(-1, 2, 2)
        width = max(2.0, 0.004 * self.size[1])
        return _Scene(px, colours, radius, seg, width, polygons), rng

    def render(self, source, t: Optional[float] = None, path=None) -> np.ndarray:
        """Draw one frame; return it as an (H, W, 3) uint8 array, and write a PNG at `path`.

        source: a Simulation, or a mapping of tank-frame arrays ("position", and
        "pressure" / "velocity" / "walls" as the field needs), with `t` given.
        """
        t0 = time.perf_counter()
        if t is None:
            if not hasattr(source, "t"):
                raise ValueError("render: give t with arrays")
            t = source.t
        pos, values, walls = self._data(source)
        scene, rng = self._scene(pos, values, walls, float(t))
        img = self._renderer.draw(scene)
        img = self._annotate(img, float(t), rng)
        if path is not None:
            from PIL import Image
            Image.fromarray(img).save(str(path), compress_level=1)
        self.render_time += time.perf_counter() - t0
        return img

    def _annotate(self, img, t, rng):
        from PIL import Image, ImageDraw
        W, H = self.size
        lay = self.layout
        pil = Image.fromarray(img)
        d = ImageDraw.Draw(pil)
        k = kinematics(self.case, t)
        text = f"{self.case.name}   t = {t:.3f} s"
        if self.case.motion.pitch is not None:
            text += f"   pitch {math.degrees(k.angle):+.2f}\u00b0"
        if self.case.motion.surge is not None:
            text += f"   surge {1000 * k.surge:+.1f} mm"
        d.text((max(4, int(0.012 * W)), max(1, (lay.band - self._font.size) // 2)), text,
               fill=(0, 0, 0), font=self._font)
        x0 = W - lay.panel + max(4, int(0.1 * lay.panel))
        top = lay.band + max(4, int(0.05 * H))
        if rng is None:  # legend
            s = max(6, self._small.size)
            for i, (label, colour) in enumerate((("fluid", FLUID_COLOUR), ("wall", WALL_PARTICLE_COLOUR))):
                y = top + i * int(1.8 * s)
                d.rectangle([x0, y, x0 + s, y + s], fill=colour)
                d.text((x0 + int(1.5 * s), y - 1), label, fill=(0, 0, 0), font=self._small)
        else:
            lo, hi = rng
            unit, factor = ("p [Pa]", 1.0) if self.field == "pressure" else ("|v| [m/s]", 1.0)
            if self.field == "pressure" and max(abs(lo), abs(hi)) >= 1e4:
                unit, factor = "p [kPa]", 1e-3
            d.text((x0, top), unit, fill=(0, 0, 0), font=self._small)
            bar_top = top + int(1.6 * self._small.size)
            bar_bottom = H - max(6, int(0.06 * H))
            bar_w = max(6, int(0.16 * lay.panel))
            if bar_bottom - bar_top >= 8:
                n = bar_bottom - bar_top
                lut = self._lut()
                idx = np.clip(((1.0 - np.arange(n) / max(n - 1, 1)) * 255).astype(np.int64), 0, 255)
                strip = np.repeat(lut[idx][:, None, :], bar_w, axis=1)
                pil.paste(Image.fromarray(strip), (x0, bar_top))
                d.rectangle([x0, bar_top, x0 + bar_w - 1, bar_bottom - 1], outline=(0, 0, 0))
                for v in self._ticks(lo, hi, 5 if n > 80 else 3 if n > 30 else 2):
                    y = bar_bottom - 1 - (v - lo) / (hi - lo if hi > lo else 1.0) * (n - 1)
                    d.line([(x0 + bar_w, y), (x0 + bar_w + 3, y)], fill=(0, 0, 0))
                    d.text((x0 + bar_w + 5, y - self._small.size / 2 - 1),
                           _format_tick(v * factor, (hi - lo) * factor), fill=(0, 0, 0), font=self._small)
        return np.asarray(pil)

    def _ticks(self, lo, hi, n):
        key = (lo, hi, n)
        if getattr(self, "_tick_key", None) != key:
            from matplotlib.ticker import MaxNLocator
            vals = MaxNLocator(n).tick_values(lo, hi) if hi > lo else np.array([lo])
            span = hi - lo
            self._tick_vals = [v for v in vals if lo - 1e-9 * span <= v <= hi + 1e-9 * span]
            self._tick_key = key
        return self._tick_vals

    # ------------------------------------------------------------------ cleanup
    def close(self):
        if self._renderer is not None:
            self._renderer.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


# --------------------------------------------------------------------------------------
# video

VIDEO_HINT = 'pip install "taichi_slosh[video]"'


def encode_video(frames_dir, mp4_path, fps: float) -> int:
    """Encode frames_dir/frame_*.png into an H.264 mp4; return the number of frames.

    Needs imageio and imageio-ffmpeg (its bundled ffmpeg): without them a RuntimeError says
    how to install them. Odd frame sizes are padded to even ones (yuv420p needs them).
    """
    try:
        import imageio.v2 as imageio
        import imageio_ffmpeg  # noqa: F401  (the bundled ffmpeg binary)
    except ImportError as err:
        raise RuntimeError(f"video encoding needs imageio and imageio-ffmpeg ({err}); "
                           f"install them with: {VIDEO_HINT}") from err
    frames = sorted(Path(frames_dir).glob("frame_*.png"))
    if not frames:
        raise FileNotFoundError(f"no frame_*.png in {frames_dir}")
    if not fps > 0:
        raise ValueError(f"fps: must be > 0, got {fps!r}")
    mp4_path = Path(mp4_path)
    mp4_path.parent.mkdir(parents=True, exist_ok=True)
    writer = imageio.get_writer(str(mp4_path), fps=float(fps), codec="libx264", quality=8,
                                pixelformat="yuv420p", macro_block_size=1,
                                ffmpeg_log_level="error")
    count = 0
    try:
        for f in frames:
            img = np.asarray(imageio.imread(f))
            if img.ndim == 2:
                img = np.repeat(img[:, :, None], 3, axis=2)
            img = img[:, :, :3]
            ph, pw = img.shape[0] % 2, img.shape[1] % 2
            if ph or pw:
                img = np.pad(img, ((0, ph), (0, pw), (0, 0)), mode="edge")
            writer.append_data(img)
            count += 1
    finally:
        writer.close()
    return count
