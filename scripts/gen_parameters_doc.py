#!/usr/bin/env python3
"""Writes docs/parameters.md from `tebvs --help` (the parameter registry), or with --check
fails if the file is out of date.  usage: gen_parameters_doc.py TEBVS_BINARY [--check]"""
import re
import subprocess
import sys
from pathlib import Path

binary = sys.argv[1]
check = "--check" in sys.argv
doc = Path(__file__).resolve().parent.parent / "docs" / "parameters.md"
help_text = subprocess.run([binary, "--help"], check=True, capture_output=True, text=True).stdout
lines = ["# Parameters", "",
         "Generated from the parameter registry (`core/parameters.cc`) by",
         "`scripts/gen_parameters_doc.py build/tebvs`; a test fails when it is out of date.",
         "Each is a field of the named section of the problem file and a flag of the same name;",
         "`enum` and `list` rows take names (a list: a JSON array, a comma-separated flag) and are",
         "named by their flag (`admm_preset` is `/admm/preset`, `method` the top-level `method`);",
         "a name without `--` in `tebvs --help` (`footprint_type`) is set in the file only.",
         "`tebvs params` lists every JSON path.",
         "Defaults are teb_local_planner's unless the name is tebvs's own (see docs/formats.md).",
         ""]
# A section the registry lists twice (`simulation`, around `noise`) gets one table, in the order
# of its first appearance.
sections = {}
section = None
for line in help_text.splitlines():
    m = re.match(r"^  \[(\w+)\]$", line)
    if m:
        section = m.group(1)
        sections.setdefault(section, [])
        continue
    # Rows without a flag (name options set in the file only) have no "--".
    m = re.match(r"^  (?:--)?(\w+) \((\w+)\) default ([^,]+), (.+?): (.+)$", line)
    if m and section:
        name, typ, default, rng, meaning = m.groups()
        sections[section].append(f"| `{name}` | {typ} | {default} | {rng} | {meaning} |")
for section, rows in sections.items():
    lines += ["", f"## `{section}`", "", "| name | type | default | range | meaning |",
              "| --- | --- | --- | --- | --- |"] + rows
# The teb_local_planner mapping (core/teb_local_planner_table.h), from
# `tebvs params --teb_local_planner`: every field of TebConfig and footprint_model.
mapping = subprocess.run([binary, "params", "--teb_local_planner"], check=True,
                         capture_output=True, text=True).stdout.splitlines()[1:]
lines += ["", "## teb_local_planner mapping", "",
          "Every field of teb_local_planner 0.9.1's `TebConfig` (the list and where it came from:",
          "`test/data/ros_params/teb_config_fields.txt`) and the plugin's `footprint_model`, as a",
          "teb_local_planner YAML read with `--ros_params` or `\"ros_params\"` takes it",
          "(docs/formats.md, \"ROS parameter files\"): `same` and `renamed` keys set the tebvs",
          "parameter named, `footprint_model` sets `robot.footprint`; a `min_turning_radius` > 0 makes",
          "the robot `car_like` and a `max_vel_y` > 0 `omni` unless the JSON names its kinematics.",
          "Every other key is reported as not applied (a warning, or exit 2 with `--strict`).",
          "Generated from `core/teb_local_planner_table.h`; test/core/teb_mapping_test.cc fails when",
          "the table and the registry or the field list disagree.",
          "", "| teb_local_planner | group | kind | tebvs | note |", "| --- | --- | --- | --- | --- |"]
for row in mapping:
    field, group, kind, tebvs, note = row.split("\t")
    lines.append(f"| `{field}` | {group} | {kind} | {('`' + tebvs + '`') if tebvs else ''} | {note} |")
text = "\n".join(lines) + "\n"
if check:
    if not doc.exists() or doc.read_text() != text:
        sys.exit(f"{doc} is out of date: run scripts/gen_parameters_doc.py {binary}")
else:
    doc.write_text(text)
