"""Region names: the seed's four, their fixed colours, joints, and the regions whose shares may
be added up without counting a contact twice."""

from .fdi import fdi_jaw, tooth_number

# The seed's four regions keep fixed colours in every figure: left side cool, right side warm.
MAIN_REGIONS = ["LDA", "RDA", "LJ", "RJ"]
FIXED_COLOURS = {"LDA": "#1f77b4", "RDA": "#d62728", "LJ": "#9467bd", "RJ": "#ff7f0e"}
# Further regions (per-tooth "T36", ...) draw from what is left of tab10, then tab20's light tints.
EXTRA_COLOURS = ["#2ca02c", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f",
                 "#98df8a", "#c49c94", "#f7b6d2", "#9edae5", "#dbdb8d", "#c7c7c7",
                 "#aec7e8", "#ff9896", "#c5b0d5", "#ffbb78"]
MAX_PLOTTED_REGIONS = 8


def region_colours(names):
    colours = {}
    extra = iter(EXTRA_COLOURS * (len(names) // len(EXTRA_COLOURS) + 1))
    for n in names:
        colours[n] = FIXED_COLOURS.get(n) or next(extra)
    return colours


def is_joint(region):
    # LJ/RJ, or names such as "TMJ_L", "left_joint": everything else is a dental arch or a tooth.
    r = region.upper()
    return r in ("LJ", "RJ") or "TMJ" in r or "JOINT" in r


def own_regions(names):
    """(regions, note): the regions whose vertical shares may be added up without counting a
    contact twice. Without teeth every region is a label of its own (the goat's LDA, RDA, LJ, RJ).
    With teeth (T## by FDI number) the own labels are the teeth and LJ/RJ; the rest (LDA, RDA,
    molars, ...) are unions of teeth. A tooth contact also lies in one upper and one lower tooth
    (a region holds a contact when either side's node is in it), so only one jaw's teeth are
    added up: the upper ones (the jaw the forces act on), or the lower ones if there are none.
    A food bolus (the engine's region `bolus`, a part of the upper jaw) is a label of its own: its
    contacts lie in it and in the lower tooth it sits on, in no upper tooth."""
    teeth = [r for r in names if tooth_number(r) is not None]
    if not teeth:
        return list(names), "all regions"
    upper = [r for r in teeth if fdi_jaw(tooth_number(r)) == "upper"]
    lower = [r for r in teeth if fdi_jaw(tooth_number(r)) == "lower"]
    jaw_teeth, jaw, other = (upper, "upper", lower) if upper else (lower, "lower", upper)
    joints = [r for r in names if r in ("LJ", "RJ", "bolus")]
    own = [r for r in names if r in jaw_teeth or r in joints]
    unions = [r for r in names if r not in teeth and r not in joints]
    note = f"{jaw} teeth" + (f", {', '.join(joints)}" if joints else "")
    left_out = ([f"the {'lower' if jaw == 'upper' else 'upper'} teeth (the same contacts)"] if other else [])
    left_out += [f"the unions {', '.join(unions)}"] if unions else []
    if left_out:
        note += "; leaving out " + " and ".join(left_out)
    return own, note
