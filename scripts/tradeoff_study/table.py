"""The measured speed-accuracy table that `capsph choose` reads (data/tradeoff_table.toml).

Written from a sweep's rows (`scripts/tradeoff --update-table`, after the errors are filled in):
per problem, what it measures and its reference, how its default setting was run (the scene and
the --set values) and the resolved parameters that run recorded (its physics: the chooser
re-resolves the same scene and overrides and warns when they differ), the program and physics
revision it was measured with; then one entry per setting with its measured value, error, CPU
time and the --set values that make it differ from the default. Layout in docs/tradeoff.md.
"""
import datetime
import json
import math
import os

import recommend
import settings as ts

FORMAT_VERSION = 1
# Statuses whose measurement the chooser may offer (not steady / fit warning rows are kept in the
# table for the record, with their status, but never chosen).
CHOOSABLE = ("ok",)


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("nan" if math.isnan(v) else ("inf" if v > 0 else "-inf"))
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return json.dumps(str(v), ensure_ascii=False)  # a JSON string is a TOML basic string


def entries(pairs):
    """key = value lines; absent values (None, "") are left out, as the reader expects."""
    return [f"{k} = {toml_value(v)}" for k, v in pairs if v is not None and v != ""]


def compensation(p, r, default):
    """recommend.is_compensation, for the chooser to say so (None when it is not)."""
    return True if r.get("error_abs") is not None and recommend.is_compensation(r, default, p.base.spacing) else None


def problem_block(p, rows, refs, run_root, table_dir, root):
    mine = [r for r in rows if r["problem"] == p.name]
    default = next((r for r in mine if r["knob"] == "default"), None)
    if default is None or default.get("measured") is None:
        raise SystemExit(f"table: {p.name}: the default setting was not measured")
    base_overrides = p.overrides(p.base, smoke=False)
    model = p.model(os.path.join(run_root, default["run_dir"])) if default.get("run_dir") else ""
    if not model:
        raise SystemExit(f"table: {p.name}: the default run recorded no resolved parameters")
    ref, source = refs[p.name]
    if ref is None:
        raise SystemExit(f"table: {p.name}: no reference ({source})")
    out = ["", "[[problem]]"] + entries([
        ("name", p.name), ("title", p.title), ("quantity", p.quantity), ("unit", p.unit),
        ("reference", ref), ("reference_source", source),
        ("reference_text", p.reference_text),
        ("scene", os.path.relpath(os.path.join(root, p.scene), table_dir)),
        ("overrides", base_overrides), ("model", model),
        ("code_version", default.get("code_version")), ("git_description", default.get("git_description")),
        ("build", default.get("build")), ("physics_revision", default.get("physics_revision"))])
    for r in mine:
        s = ts.setting_of(p.base, r["knob"], r["value"])
        changed = [o for o in p.overrides(s, smoke=False) if o not in base_overrides]
        out += ["", "[[problem.setting]]"] + entries([
            ("label", r["label"]), ("knob", r["knob"]), ("value", str(r["value"])),
            ("status", r["status"]), ("measured", r.get("measured")), ("scatter", r.get("scatter")),
            ("error_abs", r.get("error_abs")), ("error_rel", r.get("error_rel")),
            ("change_rel", r.get("change_rel")), ("cpu_s", r.get("cpu_s")),
            ("compensation", compensation(p, r, default)), ("set", changed)])
    return out


def write(path, problems, rows, refs, run_root, meta, root):
    """Writes the table atomically (a reader never sees half of it)."""
    table_dir = os.path.dirname(os.path.abspath(path))
    lines = ["# capsph's measured speed-accuracy table (docs/tradeoff.md), read by `capsph choose`.",
             "# Written by `scripts/tradeoff --update-table` from the sweep's runs: do not edit.",
             "", "[table]"] + entries([
        ("format_version", FORMAT_VERSION),
        ("written", datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")),
        ("sweep", meta.get("command", "")), ("source", meta.get("source", "")),
        ("cost", "CPU seconds of one-thread runs (user + system), one run at a time"),
        ("choosable_status", list(CHOOSABLE))])
    for p in problems:
        lines += problem_block(p, rows, refs, run_root, table_dir, root)
    tmp = f"{path}.tmp.{os.getpid()}"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)
    return path
