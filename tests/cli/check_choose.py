#!/usr/bin/python3
"""`capsph choose` against the measured table it reads (docs/tradeoff.md), for every quantity:
the setting it names for a bound is the cheapest one the table says meets it (found here
independently, by brute force over the table's rows); a bound below every measured error exits 1
naming the most accurate setting; the committed table is reported stale for every problem measured
at another physics revision than the program's, and a warning on it names why. A copy made fresh
for one problem (its model as a one-step run of this capsph records it, this physics revision)
answers without a warning; a copy of that whose recorded physics differs (a wall strength
changed; a physics revision from the future) still answers, with a warning that names the
difference. Usage: check_choose.py CAPSPH TABLE WORK_DIR"""
import json
import os
import re
import subprocess
import sys
import tomllib

capsph, table_path, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
with open(table_path, "rb") as f:
    table = tomllib.load(f)
choosable = table["table"].get("choosable_status", ["ok"])


def choose(*args, table_file=table_path):
    return subprocess.run([capsph, "choose", *args, "--table", table_file],
                          capture_output=True, text=True)


def fail(message, result=None):
    print("FAIL: " + message)
    if result is not None:
        print(result.stdout, result.stderr)
    sys.exit(1)


def candidates(p, key):
    """(error, cpu, label) of the settings the chooser may offer (not the reference's own)."""
    return [(s[key], s["cpu_s"], s["label"]) for s in p["setting"]
            if s["status"] in choosable and s["label"] != p["reference_source"]
            and key in s and s.get("cpu_s", 0) > 0]


def revision_of_program():
    version = subprocess.run([capsph, "--version"], capture_output=True, text=True).stdout
    return int(re.search(r"physics revision (\d+)", version).group(1))


STALE = re.compile(r"^capsph choose: warning: the table may be stale for (\w+): (.*)\. Re-measure "
                   r"with scripts/tradeoff --update-table \(docs/tradeoff\.md\)\.$")
revision = revision_of_program()
stale_reasons = {}  # problem: the reasons its warning gives, on the committed table

listed = choose("--list")
if listed.returncode != 0 or any(p["name"] not in listed.stdout for p in table["problem"]):
    fail("--list does not name every problem", listed)
checked = 0
for p in table["problem"]:
    rel = candidates(p, "error_rel")
    if not rel:
        fail(f"{p['name']}: no candidate settings in the table")
    errors = sorted({e for e, _, _ in rel})
    # Bounds between the measured errors, so each picks a different cheapest setting.
    bounds = [(errors[k] + errors[k + 1]) / 2 for k in range(len(errors) - 1)] + [1.5 * errors[-1]]
    for bound in bounds:
        expected = min((cpu, label) for e, cpu, label in rel if e <= bound)[1]
        r = choose(p["name"], "--error", repr(bound))
        if r.returncode != 0:
            fail(f"{p['name']} --error {bound}: exit {r.returncode}", r)
        got = re.search(r"cheapest setting that meets it:\n  (\S+):", r.stdout)
        if not got or got.group(1) != expected:
            fail(f"{p['name']} --error {bound}: chose {got and got.group(1)}, the table's cheapest is {expected}", r)
        # The committed table may be older than the physics (docs/tradeoff.md, Staleness): the
        # answer is still given, with the documented warning and nothing else on stderr.
        # One warning line per reason.
        for line in r.stderr.splitlines():
            warning = STALE.match(line)
            if not warning or warning.group(1) != p["name"]:
                fail(f"{p['name']}: unexpected output on stderr", r)
            reasons = stale_reasons.setdefault(p["name"], [])
            if warning.group(2) not in reasons:
                reasons.append(warning.group(2))
        checked += 1
    if p["unit"] == "deg":
        absolute = candidates(p, "error_abs")
        bound = sorted(e for e, _, _ in absolute)[len(absolute) // 2]
        expected = min((cpu, label) for e, cpu, label in absolute if e <= bound)[1]
        r = choose(p["name"], "--error", f"{bound}deg")
        got = re.search(r"cheapest setting that meets it:\n  (\S+):", r.stdout)
        if r.returncode != 0 or not got or got.group(1) != expected:
            fail(f"{p['name']} --error {bound}deg: chose {got and got.group(1)}, expected {expected}", r)
        checked += 1
    most_accurate = min((e, cpu, label) for e, cpu, label in rel)
    r = choose(p["name"], "--error", repr(most_accurate[0] / 2))
    if r.returncode != 1 or "no measured setting meets" not in r.stdout or most_accurate[2] not in r.stdout:
        fail(f"{p['name']}: an unmeetable bound did not exit 1 naming {most_accurate[2]}", r)
    checked += 1

# Every problem measured at another revision is reported with that reason; a warning on a problem
# of this revision names a difference of the model.
for p in table["problem"]:
    reasons = "; ".join(stale_reasons.get(p["name"], []))
    if p["physics_revision"] != revision and \
            f"measured at physics revision {p['physics_revision']}" not in reasons:
        fail(f"{p['name']}: measured at physics revision {p['physics_revision']}, this capsph "
             f"is at {revision}, and no staleness warning says so")
    if reasons and p["physics_revision"] == revision and "resolves to other physics" not in reasons:
        fail(f"{p['name']}: a staleness warning without a difference of the model: {reasons}")

# A copy fresh for the problem with a repulsive wall in its model: the model as a one-step run of
# this capsph records it (the step limit put back as the table has it), this physics revision.
with open(table_path) as f:
    text = f.read()
table_dir = os.path.dirname(os.path.abspath(table_path))
text = re.sub(r'^scene = "(.*)"$',
              lambda m: f'scene = "{os.path.normpath(os.path.join(table_dir, m.group(1)))}"',
              text, flags=re.M)
problem = next((p for p in table["problem"] if "\n[repulsive_wall]\nstrength = " in p["model"]),
               None)
if problem is None:
    fail("no [repulsive_wall] in any model of the table")
name = problem["name"]
one_step = os.path.join(work, "one_step")
command = [capsph, "run", os.path.normpath(os.path.join(table_dir, problem["scene"])),
           "--out", one_step, "--quiet", "--threads", "1"]
for o in problem["overrides"] + ["time.max_steps=1"]:
    command += ["--set", o]
r = subprocess.run(command, capture_output=True, text=True)
if r.returncode != 0:
    fail(f"the one-step run of {name} failed", r)
with open(os.path.join(one_step, "run.toml"), "rb") as f:
    model = re.sub(r"^max_steps = 1$", "max_steps = -1  # no limit",
                   tomllib.load(f)["run"]["parameters"], count=1, flags=re.M)
blocks = re.split(r"(?m)^(?=\[\[problem\]\]$)", text)
for k, block in enumerate(blocks):
    if re.search(rf'^name = "{name}"$', block, flags=re.M):
        block = re.sub(r"^model = .*$", lambda m: "model = " + json.dumps(model), block, count=1,
                       flags=re.M)
        blocks[k] = re.sub(r"^physics_revision = \d+$", f"physics_revision = {revision}", block,
                           count=1, flags=re.M)
text = "".join(blocks)
fresh = os.path.join(work, "fresh.toml")
with open(fresh, "w") as f:
    f.write(text)
r = choose(name, "--error", "50%", table_file=fresh)
if r.returncode != 0 or r.stderr:
    fail(f"{name}: a table fresh for this capsph is reported stale", r)

# Stale copies of it: the recorded repulsive wall changed, and a physics revision from the future.
wall = re.search(r"\\n\[repulsive_wall\]\\nstrength = ([0-9.e+-]+)", text)
stale = os.path.join(work, "stale_wall.toml")
with open(stale, "w") as f:
    f.write(text.replace(wall.group(0), wall.group(0).replace(wall.group(1), "123.5"), 1))
r = choose(name, "--error", "50%", table_file=stale)
if r.returncode != 0 or "stale" not in r.stderr or "strength = 123.5" not in r.stderr:
    fail("a changed wall model is not reported as stale", r)
future = os.path.join(work, "stale_revision.toml")
with open(future, "w") as f:
    f.write(re.sub(r"^physics_revision = (\d+)$",
                   lambda m: f"physics_revision = {int(m.group(1)) + 1}", text, flags=re.M))
r = choose(name, "--error", "50%", table_file=future)
if r.returncode != 0 or "physics revision" not in r.stderr:
    fail("a table of another physics revision is not reported as stale", r)
bad = choose("no_such_quantity", "--error", "1%")
if bad.returncode != 2 or "unknown quantity" not in bad.stderr:
    fail("an unknown quantity does not exit 2", bad)
for p, reasons in stale_reasons.items():
    print(f"note: the committed table is stale for {p}: {'; '.join(reasons)}")
print(f"ok: {checked} choices agree with the table, unmeetable bounds exit 1, the committed table "
      f"stale for {len(stale_reasons)} of {len(table['problem'])} problems, a fresh copy not, "
      "stale copies warned")
