"""Knob settings of the speed-accuracy sweep, and the scene overrides every problem shares.

The sweep moves one knob at a time away from the cases' default (Gaussian kernel, h = 1.3 L0,
pair-force range 6 L0, safety 1, c = 10 m/s, double precision). Whatever a knob changes, the
physics asked for stays the same: sigma = 0.073 N/m through the program's `surface_tension` key,
the same liquid-solid strength ratio, walls as thick as the pair-force range, the wall
repulsion K balancing the same cohesive pressure (docs/capillary.md, docs/sessile.md,
docs/tube.md). So a setting's error is what the cheaper numerics cost, not a changed liquid.
"""
import dataclasses
import math

SIGMA = 0.073              # N/m, asked for by every problem
CALIBRATION_RATIO = 1.027  # measured / continuum sigma of the cases' spline at 6 L0 (docs/capillary.md)
# s_ll the program derives for SIGMA at range 6 L0 (resolved parameters of a run record). For a
# fixed shape the continuum sigma per unit strength grows as (range/L0)^4, so the liquid-solid
# strength of a ratio r at range k L0 is r * S_LL_6 * (6/k)^4: the same scaling the program uses.
S_LL_6 = 0.037174182178060435

# Values tried for each knob (besides the default); L0 values are per problem.
KNOB_VALUES = {
    "kernel": ["cubic_spline", "wendland_c2"],
    "h_over_L0": [1.0, 1.6, 2.0],
    "range_over_L0": [4.0, 5.0, 7.0],
    "safety": [0.5, 1.5, 2.0],
    "sound_speed": [7.0, 14.0, 20.0],
    "precision": ["mixed", "float"],
}
FIELD_OF_KNOB = {"L0": "spacing", "kernel": "kernel", "h_over_L0": "h_over_spacing",
                 "range_over_L0": "range_over_spacing", "safety": "safety",
                 "sound_speed": "sound_speed", "precision": "precision"}
# Not knobs of this program: the cell list is rebuilt (and the particles reordered) every step.
NOT_APPLICABLE = {"neighbour-list reuse": "the cell list is rebuilt every step (docs/performance.md)"}


@dataclasses.dataclass(frozen=True)
class Setting:
    knob: str  # "default" or the one knob changed
    value: object
    spacing: float
    kernel: str = "gaussian"
    h_over_spacing: float = 1.3
    range_over_spacing: float = 6.0
    safety: float = 1.0
    sound_speed: float = 10.0
    precision: str = ""  # "": the key is not set (the program's default, double)

    @property
    def label(self):
        if self.knob == "default":
            return "default"
        if self.knob == "L0":
            return f"L0={self.value * 1e3:.3g}mm" if self.value >= 1e-3 else f"L0={self.value * 1e6:.3g}um"
        return f"{self.knob}={self.value:g}" if isinstance(self.value, float) else \
            f"{self.knob}={self.value}"

    @property
    def slug(self):
        return self.label.replace("=", "_").replace(".", "p")

    @property
    def h(self):
        return self.h_over_spacing * self.spacing

    @property
    def pair_range(self):
        return self.range_over_spacing * self.spacing

    def liquid_strength(self):
        return S_LL_6 * (6.0 / self.range_over_spacing) ** 4

    def wall_layers(self):
        """Rows of a wall as thick as the pair-force range (a thinner one adheres less)."""
        return math.ceil(self.range_over_spacing - 1e-9)


def setting_of(base, knob, value):
    """The problem's default setting `base` with one knob changed ("default": nothing changed)."""
    if knob == "default":
        return base
    return dataclasses.replace(base, knob=knob, value=value, **{FIELD_OF_KNOB[knob]: value})


def sweep(base, spacings, knob_values=None):
    """The default setting, then every knob value, one knob at a time (knob_values: the
    problem's own, default KNOB_VALUES)."""
    out = [base]
    out += [setting_of(base, "L0", L0) for L0 in spacings if not math.isclose(L0, base.spacing)]
    out += [setting_of(base, k, v) for k, values in (knob_values or KNOB_VALUES).items() for v in values]
    return out


def num(x):
    return repr(float(x))


def common_overrides(s, materials, liquid_solid=None):
    """--set values every problem takes: the knobs, and sigma asked for at this range.

    liquid_solid: (solid material name, s_ls/s_ll) for scenes with a wetted solid."""
    strength = [f'{{ a = "liquid", b = "liquid", surface_tension = {num(SIGMA)} }}']
    if liquid_solid:
        solid, ratio = liquid_solid
        strength.append(f'{{ a = "liquid", b = "{solid}", s = {num(ratio * s.liquid_strength())} }}')
    o = [f"discretisation.spacing={num(s.spacing)}",
         f"discretisation.kernel={s.kernel}",
         f"discretisation.h_over_spacing={num(s.h_over_spacing)}",
         f"time.safety={num(s.safety)}",
         f"pair_force.range={num(s.pair_range)}",
         f"pair_force.calibration_ratio={num(CALIBRATION_RATIO)}",
         "pair_force.strength=[" + ", ".join(strength) + "]"]
    o += [f"material[{m}].sound_speed={num(s.sound_speed)}" for m in range(materials)]
    if s.precision:
        o.append(f"discretisation.precision={s.precision}")
    return o


def wall_overrides(s, case):
    """Monaghan-Kajtar wall of the case (`case`: its parsed TOML), scaled with the setting. A
    range of 0 in the case (the kernel's h, which the h knob would move, and a range of 2.5 L0
    blows drops off the wall, docs/sessile.md) is pinned at 1.3 L0; another keeps its ratio to
    the case's L0. K scales as 1/pair-range from the case's (it holds off the bulk pressure that
    balances the cohesive virial ~ sigma/range)."""
    wall = case.get("repulsive_wall")
    if wall is None:
        return []
    case_spacing = case["discretisation"]["spacing"]
    case_range = case["pair_force"]["range"]
    reach = 1.3 * s.spacing if wall.get("range", 0.0) == 0 else wall["range"] / case_spacing * s.spacing
    return [f"repulsive_wall.range={num(reach)}",
            f"repulsive_wall.strength={num(wall['strength'] * case_range / s.pair_range)}"]


def liquid_solid_ratio(case, solid):
    """s_ls / s_ll of the case's pair-force strengths (the liquid is material "liquid")."""
    strength = {frozenset((e["a"], e["b"])): e.get("s") for e in case["pair_force"]["strength"]}
    ll, ls = strength.get(frozenset(["liquid"])), strength.get(frozenset(["liquid", solid]))
    if ll is None or ls is None:
        raise SystemExit(f"tradeoff: the case gives no s for liquid-liquid and liquid-{solid}")
    return ls / ll
