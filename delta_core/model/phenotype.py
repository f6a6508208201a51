"""MakeHuman's phenotype space: macro-slider values -> target weights, and random adults.

The macro targets of ``targets/macrodetails`` (and the breast targets) are corner shapes of a
grid over gender, age, muscle, weight, height, proportions, cup size and firmness; a body is
their multilinear interpolation (MakeHuman's ``MacroModifier`` scheme): each slider value gives
hat-function weights over its levels and a corner target's weight is the product of the
weights of its levels. Local targets (``arms/``, ``nose/``, ...) come in decr/incr pairs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Slider knots and the level name reached at each (``""``: no target at that knot).
LEVELS: dict[str, tuple[tuple[float, ...], tuple[str, ...]]] = {
    "gender": ((0.0, 1.0), ("female", "male")),
    "age": ((0.0, 0.1875, 0.5, 1.0), ("baby", "child", "young", "old")),
    "muscle": ((0.0, 0.5, 1.0), ("minmuscle", "averagemuscle", "maxmuscle")),
    "weight": ((0.0, 0.5, 1.0), ("minweight", "averageweight", "maxweight")),
    "height": ((0.0, 0.5, 1.0), ("minheight", "", "maxheight")),
    "proportions": ((0.0, 0.5, 1.0), ("uncommonproportions", "", "idealproportions")),
    "cupsize": ((0.0, 0.5, 1.0), ("mincup", "averagecup", "maxcup")),
    "firmness": ((0.0, 0.5, 1.0), ("minfirmness", "averagefirmness", "maxfirmness")),
}
RACES = ("african", "asian", "caucasian")
#: Adult stature (m), mean and standard deviation per sex, that the height slider is solved for.
STATURE = {"female": (1.63, 0.07), "male": (1.77, 0.075)}
#: Local-target groups of ``target.json`` varied for the body space and for the head space.
BODY_GROUPS = ("arms", "breast", "buttocks", "feet", "hands", "hip", "legs", "neck", "pelvis",
               "stomach", "torso")
FACE_GROUPS = ("cheek", "chin", "ears", "eyebrows", "eyes", "forehead", "head", "mouth", "nose")

_LEVEL_OF = {name: var for var, (_, names) in LEVELS.items() for name in names if name}
_LEVEL_OF.update({r: "race" for r in RACES})


def age_slider(years: np.ndarray) -> np.ndarray:
    """MakeHuman's age slider for ``years`` (``Human.setAgeYears``): 1 y -> 0, 25 y -> 0.5,
    90 y -> 1, linear in between."""
    years = np.asarray(years, dtype=np.float64)
    return np.interp(years, [1.0, 25.0, 90.0], [0.0, 0.5, 1.0])


def level_weights(var: str, values: np.ndarray) -> dict[str, np.ndarray]:
    """Hat-function weights ``(N,)`` of each level of slider ``var`` at ``values (N,)``."""
    knots, names = LEVELS[var]
    out = {}
    for i, name in enumerate(names):
        if name:
            out[name] = np.interp(values, knots, np.eye(len(knots))[i])
    return out


def macro_target_levels(name: str) -> tuple[str, ...] | None:
    """The level names of a macro target key (``macrodetails/...``, ``breast/female-...``), or
    ``None`` if ``name`` is not a macro target."""
    tokens = tuple(name.rsplit("/", 1)[-1].split("-"))
    if tokens and tokens[0] == "universal":
        tokens = tokens[1:]
    if len(tokens) < 3 or not all(t in _LEVEL_OF for t in tokens):
        return None
    return tokens


def macro_weights(sliders: dict[str, np.ndarray], names: list[str]) -> np.ndarray:
    """Weights ``(N, len(names))`` of the macro targets ``names`` for slider values ``(N,)``.

    ``sliders`` holds every key of ``LEVELS`` plus one ``(N,)`` array per race summing to 1.
    """
    per_level: dict[str, np.ndarray] = {}
    for var in LEVELS:
        per_level.update(level_weights(var, sliders[var]))
    for race in RACES:
        per_level[race] = np.asarray(sliders[race], dtype=np.float64)
    n = len(sliders["gender"])
    out = np.zeros((n, len(names)))
    for j, name in enumerate(names):
        levels = macro_target_levels(name)
        if levels is None:
            raise ValueError(f"not a macro target: {name}")
        out[:, j] = np.prod([per_level[lev] for lev in levels], axis=0)
    return out


@dataclass(frozen=True)
class LocalModifier:
    """One local slider: value ``x`` in [-1, 1] weights ``positive`` by max(x,0) and
    ``negative`` by max(-x,0); a one-sided slider (empty ``negative``) uses x in [0, 1]."""

    positive: tuple[str, ...]
    negative: tuple[str, ...]


def local_modifiers(catalogue: dict, groups: tuple[str, ...]) -> list[LocalModifier]:
    """Sliders of ``target.json`` for ``groups``; target names as ``group/basename``."""
    mods = []
    for group in groups:
        for cat in catalogue[group]["categories"]:
            opp = cat.get("opposites")
            if opp:
                pos = tuple(f"{group}/{opp[k]}" for k in ("positive-left", "positive-right",
                                                          "positive-unsided") if opp.get(k))
                neg = tuple(f"{group}/{opp[k]}" for k in ("negative-left", "negative-right",
                                                          "negative-unsided") if opp.get(k))
                mods.append(LocalModifier(pos, neg))
            else:
                mods.append(LocalModifier(tuple(f"{group}/{t}" for t in cat["targets"]), ()))
    return mods


def local_weights(mods: list[LocalModifier], values: np.ndarray) -> dict[str, np.ndarray]:
    """Target name -> weight ``(N,)`` for slider ``values (N, len(mods))``."""
    out: dict[str, np.ndarray] = {}
    for i, mod in enumerate(mods):
        x = values[:, i]
        for name in mod.positive:
            out[name] = out.get(name, 0.0) + np.maximum(x, 0.0)
        for name in mod.negative:
            out[name] = out.get(name, 0.0) + np.maximum(-x, 0.0)
    return out


def sample_local(mods: list[LocalModifier], n: int, sigma: float,
                 rng: np.random.Generator) -> np.ndarray:
    """Random slider values ``(n, len(mods))``: N(0, sigma) clipped to [-1, 1]; one-sided
    sliders are off half the time and |N(0, sigma)| otherwise."""
    x = np.clip(rng.normal(0.0, sigma, size=(n, len(mods))), -1.0, 1.0)
    one_sided = np.array([not m.negative for m in mods])
    on = rng.random((n, len(mods))) < 0.5
    return np.where(one_sided, np.abs(x) * on, x)


def sample_adults(sex: str, n: int, rng: np.random.Generator,
                  ages: tuple[float, float] = (18.0, 70.0)) -> dict[str, np.ndarray]:
    """``n`` random adult slider settings of ``sex`` (gender slider 0 or 1): ages uniform in
    ``ages`` years; muscle, weight, proportions, breast shape around average; a random race
    mix; ``height`` is 0.5 here and ``stature`` (m) the drawn standing height that
    :func:`solve_height` fits it to."""
    def around(mean: float, sd: float) -> np.ndarray:
        return np.clip(rng.normal(mean, sd, n), 0.0, 1.0)

    sliders = {
        "gender": np.full(n, float(sex == "male")),
        "age": age_slider(rng.uniform(*ages, n)),
        "muscle": around(0.5, 0.2),
        "weight": around(0.5, 0.2),
        "height": np.full(n, 0.5),
        "stature": STATURE[sex][0] + STATURE[sex][1] * np.clip(rng.normal(0, 1, n), -2.5, 2.5),
        "proportions": rng.uniform(0.25, 1.0, n),
        "cupsize": around(0.5, 0.2),
        "firmness": around(0.5, 0.2),
    }
    race = rng.dirichlet(np.ones(len(RACES)), n)
    sliders.update({r: race[:, i] for i, r in enumerate(RACES)})
    return sliders


def solve_height(stature: np.ndarray, at_min: np.ndarray, at_mid: np.ndarray,
                 at_max: np.ndarray) -> np.ndarray:
    """Height slider values (N,) in [0, 1] giving ``stature (N,)``, from each body's stature at
    slider 0, 0.5 and 1 (the height targets are linear on each half of the slider)."""
    low = 0.5 * (stature - at_min) / np.maximum(at_mid - at_min, 1e-9)
    high = 0.5 + 0.5 * (stature - at_mid) / np.maximum(at_max - at_mid, 1e-9)
    return np.clip(np.where(stature < at_mid, low, high), 0.0, 1.0)
