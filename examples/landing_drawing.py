"""Drawings of a FlexGearLanding run (`deck_landing.LandingRun`) to scale in the ship's transverse
plane seen from astern (x starboard, y up): a still picture at one instant and an animated GIF.

What is exact and what is drawn:

- exact (FMU outputs and parameters): the fuselage circle (`fuselage.x`, `.y`, `fuselage.radius`),
  its roll (`fuselage.roll`, drawn as a body axis), the leg roots `C + A(θ) p_i` and their clamp
  directions `A(θ) e_i` (`leg.attachAngle ψ`, `leg.splayAngle β`, docs/MODEL.md §1:
  `p_R = r (cos ψ, -sin ψ)`, `e_R = (cos β, -sin β)`, mirrored for the left leg), the feet
  (`footR.position.x/.y`, `foot.radius`), the deck line through the landing spot (`deck.x`,
  `deck.y`) with its roll (`deck.roll`);
- interpolated: the leg's shape between root and foot. The FMU's leg is a pseudo-rigid-body
  chain whose joint angles are not outputs; each leg is drawn as the cubic
  `v(s) = d (3 (s/a)² - (s/a)³) / 2` in the root's frame (`s` along the clamp direction, `v` normal
  to it), where `(a, d)` is the foot relative to the root in that frame. The cubic leaves the
  root along the clamp (zero slope, like the welded stub) and ends exactly at the foot: it is the
  shape of a cantilever under a tip load, an interpolation between the exact root and foot,
  not the chain's own shape.

Feet are coloured by contact state (`footR.inContact`, `footR.slipVelocity`): grey in the air,
green sticking (in contact, |slip| below `STICK_SLIP_VELOCITY`), red sliding.
"""

from __future__ import annotations

import math
import os

import numpy as np

# A foot in contact whose contact point moves along the deck slower than this is drawn as
# sticking. A sticking LuGre foot still creeps: its bristles deflect by up to mu_s/sigma0 = 70 um
# (the defaults) and the legs' load oscillates at about 12 Hz, so the contact point moves at
# 2 pi · 12 Hz · 70 um ≈ 5 mm/s without slipping; gross sliding is faster than the Stribeck
# velocity (friction.stribeckVelocity, 10 mm/s by default), which is the threshold.
STICK_SLIP_VELOCITY = 0.01  # m/s
# Points per drawn leg curve: smooth at any zoom of a 0.4 m leg.
LEG_POINTS = 40
# Half length of the drawn deck line [m]: a 2 m wide helideck patch around the spot.
DECK_HALF_LENGTH = 1.0
# How far the view reaches beyond the gear [m].
VIEW_MARGIN = 0.12
# Extra room below the deck for the legend and the readings [m].
TEXT_ROOM = 0.2

# Saturated and far apart, so that the GIF's palette keeps them apart.
COLOURS = {"air": "#9a9a9a", "stick": "#00b000", "slide": "#e00000"}


def leg_frames(run, k: int) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Per leg, at sample k: the root (inertial), the clamp direction A(θ) e_i and its normal Ĩ A(θ) e_i."""
    g = run.geometry
    r, psi, beta = g["fuselage.radius"], g["leg.attachAngle"], g["leg.splayAngle"]
    theta = run["fuselage.roll"][k]
    c, s = math.cos(theta), math.sin(theta)
    rotation = np.array([[c, -s], [s, c]])
    centre = np.array([run["fuselage.x"][k], run["fuselage.y"][k]])
    out = {}
    for side, mirror in (("R", 1.0), ("L", -1.0)):
        p = r * np.array([mirror * math.cos(psi), -math.sin(psi)])
        e = np.array([mirror * math.cos(beta), -math.sin(beta)])
        direction = rotation @ e
        normal = np.array([-direction[1], direction[0]])
        out[side] = (centre + rotation @ p, direction, normal)
    return out


def leg_curve(run, k: int, side: str) -> tuple[np.ndarray, float]:
    """The drawn leg `side` at sample k (LEG_POINTS × 2, root to foot) and the foot's offset `d`
    normal to the clamp direction (the deflection that the drawing shows)."""
    root, direction, normal = leg_frames(run, k)[side]
    foot = np.array([run[f"foot{side}.position.x"][k], run[f"foot{side}.position.y"][k]])
    a, d = float((foot - root) @ direction), float((foot - root) @ normal)
    xi = np.linspace(0.0, 1.0, LEG_POINTS)
    along, across = a * xi, d * (3.0 * xi**2 - xi**3) / 2.0
    return root + np.outer(along, direction) + np.outer(across, normal), d


def foot_state(run, k: int, side: str) -> str:
    """`air`, `stick` or `slide` at sample k."""
    if run[f"foot{side}.inContact"][k] < 0.5:
        return "air"
    return "stick" if abs(run[f"foot{side}.slipVelocity"][k]) < STICK_SLIP_VELOCITY else "slide"


def peak_stress_time(run) -> float:
    """The time of the largest leg stress ratio: the instant a still picture shows best."""
    ratio = np.maximum(run["legR.stressRatio"], run["legL.stressRatio"])
    return float(run.time[int(np.argmax(ratio))])


def _view_centres(run) -> np.ndarray:
    """Per sample, the centre of the view: halfway between the fuselage centre and the landing
    spot, so the camera rides with the deck (it heaves metres, the gear only centimetres
    relative to it) and the axes keep showing inertial coordinates."""
    return 0.5 * np.stack([run["fuselage.x"] + run["deck.x"], run["fuselage.y"] + run["deck.y"]], axis=-1)


def _view_extent(run) -> tuple[float, float, float]:
    """Half width, extent below and extent above the view centre, fixed for the run: the gear's
    largest extent about the centre plus VIEW_MARGIN, and TEXT_ROOM below (equal scale)."""
    centres = _view_centres(run)
    r = run.geometry["fuselage.radius"]
    dx = np.concatenate([run[f"foot{s}.position.x"] - centres[:, 0] for s in "RL"])
    dy = np.concatenate([run[f"foot{s}.position.y"] - centres[:, 1] for s in "RL"] + [run["deck.y"] - centres[:, 1]])
    top = run["fuselage.y"] - centres[:, 1] + r
    half_x = max(float(np.max(np.abs(dx))), r) + VIEW_MARGIN
    below = -float(np.min(dy)) + VIEW_MARGIN + TEXT_ROOM
    above = float(np.max(top)) + VIEW_MARGIN
    return half_x, below, above


class _Scene:
    """The artists of one drawing; `update(k)` moves them to sample k."""

    def __init__(self, ax, run, title: str) -> None:
        from matplotlib.patches import Circle

        self.run, self.ax, self.title = run, ax, title
        g = run.geometry
        self.centres = _view_centres(run)
        self.extent = _view_extent(run)
        ax.set_aspect("equal")
        ax.set_xlabel("x, to starboard [m]")
        ax.set_ylabel("y, up [m]")
        ax.grid(True, lw=0.4, alpha=0.5)
        (self.deck,) = ax.plot([], [], color="tab:blue", lw=3.0, solid_capstyle="butt", label="deck (through the landing spot)")
        (self.spot,) = ax.plot([], [], "v", color="tab:blue", ms=7)
        self.fuselage = Circle((0, 0), g["fuselage.radius"], facecolor="0.85", edgecolor="black", lw=1.5)
        ax.add_patch(self.fuselage)
        (self.axis,) = ax.plot([], [], color="black", lw=1.0)
        (self.up,) = ax.plot([], [], color="black", lw=1.0)
        self.legs = {s: ax.plot([], [], color="tab:orange", lw=2.5)[0] for s in "RL"}
        (self.straight_r,) = ax.plot([], [], color="tab:orange", lw=0.8, ls=":", label="undeformed leg")
        (self.straight_l,) = ax.plot([], [], color="tab:orange", lw=0.8, ls=":")
        self.feet = {
            s: Circle((0, 0), g["foot.radius"], facecolor=COLOURS["air"], edgecolor="black", lw=0.8, zorder=5) for s in "RL"
        }
        for foot in self.feet.values():
            ax.add_patch(foot)
        # Legend proxies for the foot colours.
        for state, label in (("air", "foot in the air"), ("stick", "foot sticking"), ("slide", "foot sliding")):
            ax.plot([], [], "o", color=COLOURS[state], mec="black", ms=8, label=label)
        ax.plot([], [], color="tab:orange", lw=2.5, label="leg (cubic between root and foot)")
        ax.legend(fontsize=7, loc="lower right", framealpha=0.9)
        self.text = ax.text(0.01, 0.01, "", transform=ax.transAxes, va="bottom", ha="left", fontsize=8, family="monospace",
                            bbox=dict(facecolor="white", alpha=0.85, edgecolor="0.7"))

    def update(self, k: int) -> list:
        run, g = self.run, self.run.geometry
        (cx, cy), (hx, below, above) = self.centres[k], self.extent
        self.ax.set_xlim(cx - hx, cx + hx)
        self.ax.set_ylim(cy - below, cy + above)
        phi = run["deck.roll"][k]
        spot = np.array([run["deck.x"][k], run["deck.y"][k]])
        tangent = np.array([math.cos(phi), math.sin(phi)])
        ends = np.array([spot - DECK_HALF_LENGTH * tangent, spot + DECK_HALF_LENGTH * tangent])
        # The deck's surface is the line; the thick stroke is drawn just below it.
        normal = np.array([-tangent[1], tangent[0]])
        stroke = ends - 0.006 * normal
        self.deck.set_data(stroke[:, 0], stroke[:, 1])
        self.spot.set_data([spot[0]], [spot[1] - 0.02])
        centre = np.array([run["fuselage.x"][k], run["fuselage.y"][k]])
        self.fuselage.center = tuple(centre)
        theta = run["fuselage.roll"][k]
        r = g["fuselage.radius"]
        body_x = np.array([math.cos(theta), math.sin(theta)])
        body_y = np.array([-math.sin(theta), math.cos(theta)])
        self.axis.set_data(*np.array([centre - r * body_x, centre + r * body_x]).T)
        self.up.set_data(*np.array([centre, centre + r * body_y]).T)
        frames = leg_frames(run, k)
        deflections = {}
        for side, straight in (("R", self.straight_r), ("L", self.straight_l)):
            curve, deflections[side] = leg_curve(run, k, side)
            self.legs[side].set_data(curve[:, 0], curve[:, 1])
            root, direction, _ = frames[side]
            line = np.array([root, root + g["leg.length"] * direction])
            straight.set_data(line[:, 0], line[:, 1])
            self.feet[side].center = (run[f"foot{side}.position.x"][k], run[f"foot{side}.position.y"][k])
            self.feet[side].set_facecolor(COLOURS[foot_state(run, k, side)])
        deg = 180.0 / math.pi
        self.text.set_text(
            f"{self.title}\n"
            f"t = {run.time[k]:6.3f} s   deck spot at y = {run['deck.y'][k]:+6.3f} m (view follows it)\n"
            f"deck roll {deg * phi:+6.2f} deg   fuselage roll {deg * theta:+6.2f} deg\n"
            f"normal force R {run['footR.normalForce'][k]:6.1f} N   L {run['footL.normalForce'][k]:6.1f} N\n"
            f"stress ratio R {run['legR.stressRatio'][k]:5.3f}     L {run['legL.stressRatio'][k]:5.3f}\n"
            f"slip R {_slip_text(run, k, 'R')}   L {_slip_text(run, k, 'L')}"
        )
        return [self.deck, self.spot, self.fuselage, self.axis, self.up, *self.legs.values(), *self.feet.values(), self.text]


def _slip_text(run, k: int, side: str) -> str:
    """The foot's slip in mm/s, or `in the air`."""
    if run[f"foot{side}.inContact"][k] < 0.5:
        return "  in the air"
    return f"{1e3 * run[f'foot{side}.slipVelocity'][k]:+7.1f} mm/s"


def _figure_size(run, width: float) -> tuple[float, float]:
    """A figure of `width` inches whose axes have the view's aspect ratio (plus the labels)."""
    hx, below, above = _view_extent(run)
    return width, (width - 1.0) * (below + above) / (2 * hx) + 1.0


def _title(run) -> str:
    mode = "passive gear" if run.passive else "active gear"
    return f"FlexGearLanding on DeckMotion, {mode}, timeOffset {run.time_offset:g} s"


def draw_still(run, at_time: float, path: str | os.PathLike) -> None:
    """The gear and the deck at the sample nearest `at_time`, to scale, into a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k = int(np.argmin(np.abs(run.time - at_time)))
    fig, ax = plt.subplots(figsize=_figure_size(run, 9.0), constrained_layout=True)
    scene = _Scene(ax, run, _title(run))
    scene.update(k)
    ax.set_title("Ship's transverse plane seen from astern, to scale", fontsize=10)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def animate(run, path: str | os.PathLike, fps: float = 25.0, slow_motion: float = 2.0) -> int:
    """An animated GIF of the whole run (matplotlib's PillowWriter), `fps` frames per second of the
    GIF, the run stretched `slow_motion` times. Returns the number of frames."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    if not (fps > 0 and slow_motion > 0):
        raise ValueError(f"animate: fps and slow_motion must be > 0 (got {fps}, {slow_motion})")
    frame_dt = 1.0 / (fps * slow_motion)  # simulated seconds per frame
    times = np.arange(run.time[0], run.time[-1] + 0.5 * frame_dt, frame_dt)
    samples = np.unique(np.clip(np.searchsorted(run.time, times), 0, len(run.time) - 1))
    fig, ax = plt.subplots(figsize=_figure_size(run, 8.0), dpi=80, constrained_layout=True)
    scene = _Scene(ax, run, _title(run))
    ax.set_title(f"Transverse plane from astern, to scale ({slow_motion:g}x slow motion)", fontsize=10)
    animation = FuncAnimation(fig, lambda i: scene.update(int(samples[i])), frames=len(samples), blit=False)
    animation.save(os.fspath(path), writer=PillowWriter(fps=fps))
    plt.close(fig)
    return len(samples)
