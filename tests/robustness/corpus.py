#!/usr/bin/python3
"""Bad-input corpus for the `uvms` tool: generates hostile inputs, runs each, classifies the result.

Every case is one command of `uvms` on inputs written into a fresh folder. Its result is exactly
one of these classes (tests/robustness/README.md):

  clear    non-zero exit with one clear `uvms: error: ...` line (names the file, key or option;
           no library-internal text; lines of at most 400 characters; echoes at most 60 bytes of
           an input file)
  valid    exit 0 and sound outputs (finite log.csv / summary.json / JSON, well-formed MJCF, figures
           written, nothing written outside the output folder); a SIGINT/SIGTERM case that stopped
           cleanly (130/143, previous results untouched, partial results written)
  crash    killed by a signal, a sanitizer report, an exit code outside the documented set
  hang     did not finish within the timeout
  silent   exit 0 on an input that must be refused, or bad outputs (NaN/inf, malformed XML, 0 rows,
           files written outside the output folder)
  lost     a failed or stopped run changed the previous run's log.csv / summary.json in the same
           --out, or a stopped run's partial files are missing or disagree
  unclear  non-zero exit but the message breaks the rules of `clear`

Exit status 0 only if every case is clear or valid. Python 3 standard library only.
"""

import argparse
import concurrent.futures
import hashlib
import json
import math
import os
import re
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time
import xml.dom.minidom
import xml.etree.ElementTree as ET
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
CLASSES = ["clear", "valid", "crash", "hang", "silent", "lost", "unclear", "skipped"]
GOOD = {"clear", "valid", "skipped"}

# Texts that only a library (not a message written for a user) produces.
INTERNAL = [
    "vector::", "basic_string", "stoul", "stod(", "stoi(", "stoll", "json.exception", "std::",
    "YAML::", "yaml-cpp", "terminate called", "Traceback", "what():", "__cxa", "nlohmann",
    "boost::", "Assertion", "assertion failed", "Segmentation fault", "core dumped",
    "libfyaml", "fy_parse", "fy_node", "out_of_range", "bad_alloc", "invalid_argument", "logic_error", "(null)",
]
SANITIZER = ["AddressSanitizer", "UndefinedBehaviorSanitizer", "LeakSanitizer", "runtime error:",
             "ThreadSanitizer", "MemorySanitizer", "SUMMARY: "]
ERR_RE = re.compile(r"^uvms(?: [a-z]+)?: error: ")
OTHER_LINE_RE = re.compile(r"^(uvms(?: [a-z]+)?: |uvms_plot\.py: |wrote |Run with --help)")
MAX_LINE = 400
MAX_ECHO = 60
DOCUMENTED_RC = {0, 1, 2, 3} | set(range(100, 128))
SIG_RC = {signal.SIGINT: 130, signal.SIGTERM: 143}


# --------------------------------------------------------------------------------------------
# cases


class Case:
    """One command of the tool on generated inputs.

    args      the tool's arguments; relative paths are relative to the case's working folder
    files     {relative path: str | bytes} written into the working folder before the run
    setup     optional callable(cwd: Path, ctx) for FIFOs, folders, links, mounts...
    cleanup   optional callable(cwd: Path) run after the case (e.g. undo chattr, umount)
    must_fail exit 0 is `silent` (the input must be refused)
    names     the error line must contain one of these (file, key or option); [] = not checked
    inputs    files whose content the message must not echo (default: `files`)
    prior     copy a good run into `prior` (the --out folder) first; a failed run must not touch it
    sig       send this signal after `sig_delay` s (a long run that must stop cleanly)
    """

    def __init__(self, family, name, args, files=None, setup=None, cleanup=None, must_fail=False,
                 names=None, inputs=None, prior=None, sig=None, sig_delay=1.0, timeout=10.0,
                 xml=None, note=""):
        self.family = family
        self.name = name
        self.id = f"{family}/{name}"
        self.args = [str(a) for a in args]
        self.files = files or {}
        self.setup = setup
        self.cleanup = cleanup
        self.must_fail = must_fail
        self.names = names
        self.inputs = inputs
        self.prior = prior
        self.sig = sig
        self.sig_delay = sig_delay
        self.timeout = timeout
        self.xml = xml
        self.note = note

    def command(self, uvms="uvms"):
        def show(a):
            if len(a) > 80:
                a = a[:60] + f"...({len(a)} chars)"
            return a if re.fullmatch(r"[\w./=:,\[\]+-]+", a) else repr(a)
        return " ".join([uvms] + [show(a) for a in self.args])


def strip_comments(text):
    """The file without its comments (so that the generator's edits find plain `key: value` text)."""
    out = []
    for line in text.splitlines():
        line = re.sub(r"(^|\s+)#.*$", "", line)
        if line.strip():
            out.append(line)
    return "\n".join(out) + "\n"


def model_text():
    return strip_comments((REPO / "models" / "paper_uvms.yaml").read_text(encoding="utf-8"))


def scenario_text(name="case1"):
    text = strip_comments((REPO / "scenarios" / f"{name}.yaml").read_text(encoding="utf-8"))
    return sub(text, "duration: 40.0", "duration: 2.0")


def sub(text, old, new, which=0):
    """Replaces occurrence `which` (0 = first, -1 = last) of old by new; old must be there."""
    idx = [m.start() for m in re.finditer(re.escape(old), text)]
    if not idx:
        raise ValueError(f"corpus generator: {old!r} not in the base text")
    i = idx[which]
    return text[:i] + new + text[i + len(old):]


LINK = """      - name: j{i}
        origin: {{xyz: [0.0, 0.0, 0.1]}}
        servo: {{torque_limit: 3.8, speed_limit: 6.5}}
        link: {{mass: 1.0, inertia: [0.01, 0.01, 0.01], com: [0.0, 0.0, 0.05], volume: 0.001,
          center_of_buoyancy: [0.0, 0.0, 0.05], added_mass: [0.1, 0.1, 0.1],
          added_inertia: [0.001, 0.001, 0.001], drag_coefficient: 1.0, diameter: 0.05,
          tip: [0.0, 0.0, 0.1]}}
"""


def chain_model(njoints, narms=1):
    """The paper's vehicle with `narms` arms of `njoints` joints each (no reference config)."""
    text = model_text()
    head = text[:text.index("\narms:")]
    out = [head, "\narms:\n"]
    for a in range(narms):
        out.append(f"  - name: arm{a}\n    joints:\n")
        out.extend(LINK.format(i=f"{a}_{i}") for i in range(njoints))
    return "".join(out)


def big_keys(n):
    return "k" * n


def build_cases():
    cases = []
    add = cases.append
    M = model_text()
    S = scenario_text()
    S2 = scenario_text("case2")

    # ---------------------------------------------------------------- model files
    def model(name, text, must_fail=True, names=("m.yaml",), cmd=("model", "check"), fname="m.yaml",
              note=""):
        add(Case("model", name, list(cmd) + [fname], files={fname: text}, must_fail=must_fail,
                 names=list(names), note=note))

    # YAML syntax
    model("syntax_unclosed_flow_seq", sub(M, "gravity: [0.0, 0.0, 9.81]", "gravity: [0.0, 0.0, 9.81"))
    model("syntax_unclosed_flow_map", sub(M, "speed_limit: 6.5}", "speed_limit: 6.5"))
    model("syntax_bad_indent", sub(M, "  mass: 104.52", "     mass: 104.52"))
    model("syntax_tab_indent", sub(M, "  mass: 104.52", "\tmass: 104.52"))
    model("syntax_unterminated_dquote", sub(M, "name: paper_uvms", 'name: "paper_uvms'))
    model("syntax_unterminated_squote", sub(M, "name: paper_uvms", "name: 'paper_uvms"))
    model("syntax_colon_colon", sub(M, "mass: 104.52", "mass: : 104.52"))
    model("syntax_stray_bracket", M + "\n]\n")
    model("syntax_stray_brace", M + "\n}\n")
    model("syntax_two_documents", M + "\n---\nname: second\n")
    model("syntax_garbage_after_end", M + "\n...\ngarbage: [\n")
    model("syntax_only_comment", "# nothing here\n")
    model("syntax_only_doc_marker", "---\n")
    model("syntax_null_document", "~\n")
    model("syntax_scalar_document", "hello\n")
    model("syntax_list_document", "- 1\n- 2\n")
    model("syntax_nul_byte", sub(M, "mass: 104.52", "mass: 10\x004.52"))
    model("syntax_complex_key", "? [a, b]\n: 1\n" + M)
    model("syntax_merge_key", sub(M, "  mass: 104.52", "  <<: {mass: 104.52}"))
    model("syntax_unknown_directive", "%FOO bar\n---\n" + M, must_fail=False)
    model("syntax_yaml_directive_2", "%YAML 2.0\n---\n" + M, must_fail=False)
    model("syntax_yaml_directive_twice", "%YAML 1.2\n%YAML 1.2\n---\n" + M)
    model("syntax_tag_directive", "%TAG !e! tag:example.com,2000:\n---\n" + M, must_fail=False)
    model("syntax_bom", "\ufeff" + M, must_fail=False)
    model("syntax_crlf", M.replace("\n", "\r\n"), must_fail=False)
    model("syntax_cr_only", M.replace("\n", "\r"), must_fail=False)
    model("syntax_latin1_comment", b"# caf\xe9\n" + M.encode())
    model("syntax_utf16", M.encode("utf-16"), must_fail=False)
    model("syntax_key_no_value_vehicle", sub(M, "vehicle:\n", "vehicle:\nvehicle_x:\n"))
    model("syntax_block_scalar_number", sub(M, "mass: 104.52", "mass: |\n    104.52"))
    model("syntax_anchor_no_node", sub(M, "mass: 104.52", "mass: &a"))

    # tags
    model("tag_custom_on_number", sub(M, "mass: 104.52", "mass: !custom 104.52"))
    model("tag_custom_on_name", sub(M, "name: paper_uvms", "name: !custom paper_uvms"))
    model("tag_custom_on_list", sub(M, "gravity: [0.0, 0.0, 9.81]", "gravity: !custom [0.0, 0.0, 9.81]"))
    model("tag_custom_on_map", sub(M, "vehicle:\n", "vehicle: !custom\n"))
    model("tag_custom_on_key", sub(M, "  mass: 104.52", "  !custom mass: 104.52"))
    model("tag_str_on_number", sub(M, "mass: 104.52", "mass: !!str 104.52"))
    model("tag_float_on_number", sub(M, "mass: 104.52", "mass: !!float 104.52"), must_fail=False)
    model("tag_verbatim_float", sub(M, "mass: 104.52", "mass: !<tag:yaml.org,2002:float> 104.52"),
          must_fail=False)
    model("tag_binary", sub(M, "mass: 104.52", "mass: !!binary aGVsbG8="))
    model("tag_python_object", sub(M, "mass: 104.52", "mass: !!python/object:os.system ls"))
    model("tag_set_top", "!!set\n" + M)
    model("tag_fuzz_diameter", "!diame,!diameterre", names=["m.yaml"])
    model("tag_fuzz_bangs", "!!!!!!!!")
    model("tag_fuzz_open_verbatim", "!<")
    model("tag_fuzz_empty_verbatim", "!<> x")
    model("tag_fuzz_anchor_tag_alias", "&a !b *c")
    model("tag_fuzz_many_tags", "!a!b!c!d: e")
    model("tag_fuzz_10k_bangs", "!" * 10000)
    model("tag_fuzz_tag_chain", " ".join(f"!t{i}" for i in range(3000)) + " x")
    model("tag_fuzz_percent", "!%ff%00 x")

    # deep nesting
    model("deep_flow_seq_100k", "[" * 100000)
    model("deep_flow_map_100k", "{a: " * 100000)
    model("deep_flow_seq_closed_10k", "x: " + "[" * 10000 + "]" * 10000 + "\n" + M)
    model("deep_block_seq_2000", "".join("  " * i + "-\n" for i in range(2000)))
    model("deep_block_map_1500", "".join(" " * i + "a:\n" for i in range(1500)))
    model("deep_inertia_10k", sub(M, "inertia: [2.4, 2.4, 2.4]", "inertia: " + "[" * 10000 + "]" * 10000),
          names=["vehicle.inertia"])
    model("deep_vehicle_value_5k", sub(M, "  mass: 104.52", "  mass: " + "{a: " * 5000 + "1" + "}" * 5000),
          names=["vehicle.mass"])
    model("deep_alias_chain", "a0: &a0 [1]\n" + "".join(f"a{i}: &a{i} [*a{i-1}]\n" for i in range(1, 2000)) + M)

    # aliases
    lol = ["l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for i in range(1, 10):
        lol.append(f"l{i}: &l{i} [" + ", ".join([f"*l{i-1}"] * 9) + "]")
    laughs = "\n".join(lol) + "\n"
    model("laughs_unknown_key", laughs + M)
    flow_laughs = "{" + ", ".join(
        ["l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"] +
        [f"l{i}: &l{i} [" + ", ".join([f"*l{i-1}"] * 9) + "]" for i in range(1, 10)]) + "}"
    model("laughs_as_inertia", sub(M, "inertia: [2.4, 2.4, 2.4]", "inertia: " + flow_laughs),
          names=["vehicle.inertia"])
    model("laughs_expanded_list", sub(M, "inertia: [2.4, 2.4, 2.4]",
                                      "inertia: [" + flow_laughs + ", *l9, *l9]"), names=["vehicle.inertia"])
    model("laughs_in_vehicle", sub(M, "  mass: 104.52", "  mass: 104.52\n  lol: " +
          "[" + ", ".join(["x"] * 9) + "]"))
    model("alias_valid_reuse", sub(sub(M, "mass: 5.90", "mass: &m 5.90"), "mass: 5.90", "mass: *m"),
          must_fail=False)
    model("alias_undefined", sub(M, "mass: 104.52", "mass: *nope"))
    model("alias_recursive", "a: &a [*a]\n" + M)
    model("alias_100k_refs", "x0: &x 1\nmany: [" + ", ".join(["*x"] * 100000) + "]\n" + M)
    model("alias_as_key", sub(M, "  mass: 104.52", "  &k mass: 104.52\n  *k : 5"))

    # huge keys and values
    model("huge_key_top_1mb", M + "\n" + big_keys(1 << 20) + ": 1\n")
    model("huge_key_vehicle_1mb", sub(M, "  mass: 104.52", "  mass: 104.52\n  " + big_keys(1 << 20) + ": 1"),
          names=["vehicle"])
    model("huge_name_1mb", sub(M, "name: paper_uvms", "name: " + "n" * (1 << 20)), must_fail=False)
    model("huge_number_1mb", sub(M, "mass: 104.52", "mass: " + "1" * (1 << 20)), names=["vehicle.mass"])
    model("huge_tiny_decimal_1mb", sub(M, "mass: 104.52", "mass: 0." + "0" * (1 << 20) + "1"),
          names=["vehicle.mass"])
    model("huge_string_for_number", sub(M, "mass: 104.52", "mass: " + "x" * (1 << 20)),
          names=["vehicle.mass"])
    model("huge_list_gravity", sub(M, "gravity: [0.0, 0.0, 9.81]", "gravity: [" + ", ".join(["1.0"] * 200000) + "]"),
          names=["environment.gravity"])
    model("huge_comment_3mb", M + "#" + "c" * (3 << 20) + "\n", must_fail=False)
    model("huge_file_5mb", M + ("#" + "c" * 1000 + "\n") * 5200, names=["m.yaml"])

    # numbers (vehicle mass unless named)
    for tag, val, fail in [
        ("nan", ".nan", True), ("NaN", ".NaN", True), ("inf", ".inf", True), ("neg_inf", "-.inf", True),
        ("plain_nan", "nan", True), ("plain_inf", "inf", True), ("1e308", "1e308", False),
        ("1e309", "1e309", True), ("neg_1e309", "-1e309", True), ("1e-308", "1e-308", False),
        ("1e-320_subnormal", "1e-320", False), ("4.9e-324", "4.9e-324", False), ("1e-400", "1e-400", True),
        ("hex", "0x10", True), ("octal", "0o17", True), ("binary", "0b101", True),
        ("underscore", "1_000", True), ("dquoted", '"104.52"', True), ("squoted", "'104.52'", True),
        ("plus", "+104.52", False), ("exp_plain", "1.0452e+2", False), ("comma", "104,52", True),
        ("unit_suffix", "104.52kg", True), ("empty_string", '""', True), ("tilde", "~", True),
        ("null", "null", True), ("zero", "0", True), ("neg_zero", "-0.0", True), ("negative", "-104.52", True),
        ("bool", "true", True), ("list", "[104.52]", True), ("map", "{a: 1}", True),
        ("dot5", ".5", False), ("trailing_dot", "5.", False), ("sexagesimal", "1:30", True),
        ("leading_zeros", "000104.52", False), ("1e999999999", "1e999999999", True),
        ("e_only", "1e", True), ("double_exp", "1e5e5", True),
    ]:
        model(f"num_mass_{tag}", sub(M, "mass: 104.52", f"mass: {val}"), must_fail=fail,
              names=["vehicle.mass"])
        cases[-1].note = f"m.yaml is paper_uvms with vehicle mass: {val}"
    for tag, old, new, fail, key in [
        ("inertia_zero", "inertia: [2.4, 2.4, 2.4]", "inertia: [0, 0, 0]", True, "vehicle.inertia"),
        ("inertia_negative", "inertia: [2.4, 2.4, 2.4]", "inertia: [2.4, 2.4, -2.4]", True, "vehicle.inertia"),
        ("inertia_nan", "inertia: [2.4, 2.4, 2.4]", "inertia: [2.4, .nan, 2.4]", True, "vehicle.inertia"),
        ("inertia_asym", "inertia: [2.4, 2.4, 2.4]", "inertia: [[2.4, 1, 0], [0, 2.4, 0], [0, 0, 2.4]]", True,
         "vehicle.inertia"),
        ("inertia_1e308", "inertia: [2.4, 2.4, 2.4]", "inertia: [1e308, 1e308, 1e308]", False, "vehicle.inertia"),
        ("inertia_1e-308", "inertia: [2.4, 2.4, 2.4]", "inertia: [1e-308, 1e-308, 1e-308]", False, "vehicle.inertia"),
        ("inertia_2x2", "inertia: [2.4, 2.4, 2.4]", "inertia: [[2.4, 0], [0, 2.4]]", True, "vehicle.inertia"),
        ("inertia_ragged", "inertia: [2.4, 2.4, 2.4]", "inertia: [[2.4, 0, 0], [0, 2.4], [0, 0, 2.4]]", True,
         "vehicle.inertia"),
        ("volume_negative", "volume: 0.11332606302", "volume: -1", True, "vehicle.volume"),
        ("volume_1e308", "volume: 0.11332606302", "volume: 1e308", False, "vehicle.volume"),
        ("density_zero", "fluid_density: 1000.0", "fluid_density: 0", True, "environment.fluid_density"),
        ("density_negative", "fluid_density: 1000.0", "fluid_density: -1000", True, "environment.fluid_density"),
        ("density_1e308", "fluid_density: 1000.0", "fluid_density: 1e308", False, "environment.fluid_density"),
        ("gravity_1e308", "gravity: [0.0, 0.0, 9.81]", "gravity: [0.0, 0.0, 1e308]", False, "environment.gravity"),
        ("gravity_inf", "gravity: [0.0, 0.0, 9.81]", "gravity: [0.0, 0.0, .inf]", True, "environment.gravity"),
        ("gravity_short", "gravity: [0.0, 0.0, 9.81]", "gravity: [0.0, 9.81]", True, "environment.gravity"),
        ("gravity_long", "gravity: [0.0, 0.0, 9.81]", "gravity: [0.0, 0.0, 9.81, 1]", True, "environment.gravity"),
        ("gravity_scalar", "gravity: [0.0, 0.0, 9.81]", "gravity: 9.81", True, "environment.gravity"),
        ("current_1e5", "current: [0.0, 0.0, 0.0]", "current: [1e5, 0.0, 0.0]", False, "environment.current"),
        ("box_zero", "box: [0.870, 0.640, 0.335]", "box: [0, 0.640, 0.335]", True, "vehicle.box"),
        ("box_negative", "box: [0.870, 0.640, 0.335]", "box: [0.870, -0.640, 0.335]", True, "vehicle.box"),
        ("drag_negative", "drag_coefficient: [1.2, 1.2, 1.2]", "drag_coefficient: [1.2, -1.2, 1.2]", True,
         "vehicle.drag_coefficient"),
        ("diameter_zero", "diameter: 0.10", "diameter: 0", True, "diameter"),
        ("diameter_negative", "diameter: 0.10", "diameter: -0.1", True, "diameter"),
        ("tip_zero", "tip: [0.0, 0.0, 0.093]", "tip: [0.0, 0.0, 0.0]", True, "tip"),
        ("tip_subnormal", "tip: [0.0, 0.0, 0.093]", "tip: [0.0, 0.0, 1e-320]", False, "tip"),
        ("axis_long", "axis: [0.0, 0.0, 1.0]", "axis: [0.0, 0.0, 2.0]", True, "axis"),
        ("axis_zero", "axis: [0.0, 0.0, 1.0]", "axis: [0.0, 0.0, 0.0]", True, "axis"),
        ("axis_nan", "axis: [0.0, 0.0, 1.0]", "axis: [.nan, 0.0, 1.0]", True, "axis"),
        ("axis_within_tol", "axis: [0.0, 0.0, 1.0]", "axis: [0.0, 0.0, 1.0000001]", False, "axis"),
        ("direction_not_unit", "direction: [1.0, 0.0, 0.0]", "direction: [1.0, 1.0, 0.0]", True, "direction"),
        ("direction_inf", "direction: [1.0, 0.0, 0.0]", "direction: [.inf, 0.0, 0.0]", True, "direction"),
        ("servo_torque_zero", "torque_limit: 3.8", "torque_limit: 0", True, "torque_limit"),
        ("servo_speed_negative", "speed_limit: 6.5", "speed_limit: -6.5", True, "speed_limit"),
        ("servo_unknown_key", "speed_limit: 6.5}", "speed_limit: 6.5, gear: 3}", True, "servo.gear"),
        ("curve_dead_band_negative", "dead_band: 1.2", "dead_band: -1.2", True, "thrust_curve.dead_band"),
        ("curve_max_below_dead", "max_voltage: 4.0", "max_voltage: 1.0", True, "thrust_curve.max_voltage"),
        ("curve_decreasing", "forward: [1.341, -1.363, -0.026]", "forward: [-1.341, -1.363, -0.026]", True,
         "thrust_curve"),
        ("curve_zero", "forward: [1.341, -1.363, -0.026]", "forward: [0, 0, 0]", True, "thrust_curve"),
        ("curve_max_1e308", "max_voltage: 4.0", "max_voltage: 1e308", False, "thrust_curve"),
        ("rpy_deg_1e308", "rpy_deg: [0.0, 90.0, 0.0]", "rpy_deg: [1e308, 90.0, 0.0]", False, "rpy_deg"),
        ("rpy_inf", "rpy_deg: [0.0, 90.0, 0.0]", "rpy: [.inf, 0.0, 0.0]", True, "rpy"),
        ("last_link_1mg", "mass: 1.40", "mass: 1e-6", False, "mass"),
        ("last_link_1e-300", "mass: 1.40", "mass: 1e-300", False, "mass"),
        ("cob_1e308", "center_of_buoyancy: [0.034080573862, 0.0, -0.03]", "center_of_buoyancy: [1e308, 0.0, -0.03]",
         False, "vehicle.center_of_buoyancy"),
        ("added_mass_negative", "added_mass: [73.19, 30.57, 99.54]", "added_mass: [73.19, -30.57, 99.54]", True,
         "vehicle.added_mass"),
        ("ref_config_nan", "joint_angles_deg: [0.0, -100.0, 100.0, 0.0, 100.0, -100.0]",
         "joint_angles_deg: [.nan, -100.0, 100.0, 0.0, 100.0, -100.0]", True, "reference_configuration"),
        ("ref_config_1e308", "joint_angles_deg: [0.0, -100.0, 100.0, 0.0, 100.0, -100.0]",
         "joint_angles_deg: [1e308, -100.0, 100.0, 0.0, 100.0, -100.0]", False, "reference_configuration"),
    ]:
        which = -1 if tag.startswith("last_link") else 0
        model(f"num_{tag}", sub(M, old, new, which), must_fail=fail, names=[key])
        cases[-1].note = f"m.yaml is paper_uvms with {old!r} -> {new[:80]!r}"

    # names
    for tag, val, fail in [
        ("latin1", b"caf\xe9", True), ("control_soh", b"a\x01b", True), ("del", b"a\x7fb", True),
        ("c1_nel", "a\u0085b".encode(), True), ("ufffe", "a\ufffeb".encode(), True),
        ("tab_escape", b'"a\\tb"', True), ("newline_escape", b'"a\\nb"', True), ("nul_escape", b'"a\\0b"', True),
        ("bell_escape", b'"a\\ab"', True), ("overlong_utf8", b"a\xc0\xafb", True),
        ("surrogate_utf8", b"a\xed\xa0\x80b", True), ("truncated_utf8", b"a\xe2\x82", True),
        ("empty", b'""', True), ("xml_markup", b"'<joint name=\"x\"/>'", False), ("double_dash", b"a--b", False),
        ("comment_close", b"'a-->b'", False), ("cdata_close", b"']]>'", False), ("entities", b"'&amp;&lt;&#0;'", False),
        ("quotes", b"'it''s \"q\"'", False), ("xml_decl", b"'<?xml version=\"1.0\"?>'", False),
        ("emoji", "robot\U0001F916".encode(), False), ("rtl_override", "a\u202eb".encode(), False),
        ("long_10k", b"n" * 10000, False), ("spaces_only", b"'   '", False), ("dashes_only", b"'----'", False),
    ]:
        mb = M.encode()
        add(Case("model", f"name_{tag}", ["model", "check", "m.yaml"],
                 files={"m.yaml": mb.replace(b"- name: right_1", b"- name: " + val, 1)},
                 must_fail=fail, names=["m.yaml"]))
    model("name_dup_joint", sub(M, "name: left_1", "name: right_1"), names=["right_1"])
    model("name_dup_body", sub(M, "name: right_link_1", "name: vehicle"), names=["vehicle"])
    model("name_dup_arm", sub(M, "- name: left", "- name: right"), names=["right"])
    model("name_dup_thruster", sub(M, "name: vertical_aft", "name: vertical_fore"), names=["vertical_fore"])
    model("name_model_number", sub(M, "name: paper_uvms", "name: 5"), must_fail=False)
    model("name_model_list", sub(M, "name: paper_uvms", "name: [a]"), names=["name"])

    # wrong types and structure
    for tag, old, new, key in [
        ("inertia_scalar", "inertia: [2.4, 2.4, 2.4]", "inertia: 5", "vehicle.inertia"),
        ("arms_map", "\narms:\n", "\narms_old:\n", "arms"),
        ("thrusters_string", "\nthrusters:\n", "\nthrusters: x\nthrusters_old:\n", "thrusters"),
        ("joints_string", "    joints:\n", "    joints: x\n    joints_old:\n", "joints"),
        ("effects_int", "drag: true", "drag: 1", "effects.drag"),
        ("effects_yes", "drag: true", "drag: yes", "effects.drag"),
        ("effects_string", "drag: true", "drag: 'true'", "effects.drag"),
        ("environment_list", "environment:\n", "environment: []\nenvironment_old:\n", "environment"),
        ("vehicle_null", "vehicle:\n", "vehicle: ~\nvehicle_old:\n", "vehicle"),
        ("unknown_top", "name: paper_uvms", "name: paper_uvms\ncolour: blue", "colour"),
        ("unknown_origin", "rpy_deg: [0.0, 90.0, 0.0]", "rpy_degs: [0.0, 90.0, 0.0]", "rpy_degs"),
        ("both_rpy", "rpy_deg: [0.0, 90.0, 0.0]", "rpy_deg: [0.0, 90.0, 0.0], rpy: [0, 0, 0]", "rpy"),
        ("missing_mass", "  mass: 104.52\n", "", "vehicle.mass"),
        ("missing_link", "        link:\n", "        link_x:\n", "link"),
        ("arm_no_joints", "  - name: left\n    joints:\n", "  - name: left\n    joints: []\n    joints_old:\n",
         "joints"),
        ("no_curve", "thrust_curve:\n", "thrust_curve_x:\n", "thrust_curve"),
        ("ref_short", "joint_angles_deg: [0.0, -100.0, 100.0, 0.0, 100.0, -100.0]",
         "joint_angles_deg: [0.0, -100.0, 100.0, 0.0, 100.0]", "reference_configuration"),
        ("ref_empty_map", "reference_configuration:\n  joint_angles_deg: [0.0, -100.0, 100.0, 0.0, 100.0, -100.0]",
         "reference_configuration: {}", "reference_configuration"),
        ("ref_both", "joint_angles_deg: [0.0, -100.0, 100.0, 0.0, 100.0, -100.0]",
         "joint_angles_deg: [0.0, -100.0, 100.0, 0.0, 100.0, -100.0]\n  joint_angles: [0, 0, 0, 0, 0, 0]",
         "reference_configuration"),
        ("thruster_item_scalar", "  - {name: lateral_bottom,", "  - 5\n  - {name: lateral_bottom,", "thrusters"),
    ]:
        model(f"type_{tag}", sub(M, old, new), names=[key])

    # duplicate keys
    model("dup_top_name", "name: other\n" + M, names=["name"])
    model("dup_vehicle_mass", sub(M, "  mass: 104.52", "  mass: 104.52\n  mass: 1.0"), names=["vehicle.mass"])
    model("dup_flow_map", sub(M, "{torque_limit: 3.8,", "{torque_limit: 3.8, torque_limit: 1.0,"),
          names=["torque_limit"])
    model("dup_quoted", sub(M, "  mass: 104.52", '  mass: 104.52\n  "mass": 1.0'), names=["vehicle.mass"])
    model("dup_arms_section", M + "\narms: []\n", names=["arms"])

    # chains
    model("chain_2000", chain_model(2000), must_fail=False)
    model("chain_9000", chain_model(9000), must_fail=False)
    model("arms_300x1", chain_model(1, narms=300), must_fail=False)

    # special files
    def special(name, path, setup=None, names=None, cmd=("model", "check")):
        add(Case("model", f"file_{name}", list(cmd) + [path], setup=setup, must_fail=True,
                 names=names if names is not None else [Path(path).name or path]))
    special("empty", "m.yaml", setup=lambda d, c: (d / "m.yaml").write_bytes(b""))
    special("dev_zero", "/dev/zero")
    special("dev_null", "/dev/null")
    special("dev_urandom", "/dev/urandom")
    special("fifo", "fifo.yaml", setup=lambda d, c: os.mkfifo(d / "fifo.yaml"))
    special("directory", "dir.yaml", setup=lambda d, c: (d / "dir.yaml").mkdir())
    special("binary", "bin.yaml", setup=lambda d, c: (d / "bin.yaml").write_bytes(
        bytes((i * 7919 + 13) % 256 for i in range(65536))))
    special("etc_passwd", "/etc/passwd", names=["/etc/passwd"])
    special("nonexistent", "nope.yaml")
    special("symlink_dev_zero", "z.yaml", setup=lambda d, c: os.symlink("/dev/zero", d / "z.yaml"))
    special("dangling_symlink", "dl.yaml", setup=lambda d, c: os.symlink("missing", d / "dl.yaml"))
    special("symlink_loop", "loop.yaml", setup=lambda d, c: os.symlink("loop.yaml", d / "loop.yaml"))
    special("trailing_slash", "m.yaml/", setup=lambda d, c: (d / "m.yaml").write_text(M), names=["m.yaml"])
    special("path_5000_chars", "a" * 5000 + ".yaml", names=["aaaa"])
    special("empty_path", "", names=["''", "empty"])
    special("dash_stdin", "-", names=["-"])
    special("sparse_3gb", "sparse.yaml", setup=lambda d, c: os.truncate(_touch(d / "sparse.yaml"), 3 << 30))
    special("proc_self_mem", "/proc/self/mem")
    special("proc_version", "/proc/version")

    # ---------------------------------------------------------------- MJCF export of hostile models
    def mjcf(name, text, extra=(), must_fail=False, names=("m.yaml",), to_file=True, xml_names=()):
        files = {"m.yaml": text} if text is not None else {}
        args = ["export", "mjcf", "m.yaml" if text is not None else "paper_uvms"] + list(extra)
        xml_path = None
        if to_file and "-o" not in extra:
            args += ["-o", "out.xml"]
            xml_path = "out.xml"
        c = Case("mjcf", name, args, files=files, must_fail=must_fail, names=list(names),
                 xml=xml_path if to_file else "-")
        c.xml_names = list(xml_names)
        add(c)
    mb = M.encode()
    for tag, val in [("xml_markup", b"'<joint name=\"x\"/>'"), ("double_dash", b"a--b"), ("comment_close", b"'a-->b'"),
                     ("cdata_close", b"']]>'"), ("entities", b"'&amp;&lt;&#0;&'"), ("quotes", b"'it''s \"q\"'"),
                     ("triple_dash", b"'---'"), ("dash_end", b"'a-'"), ("emoji", "r\U0001F916".encode()),
                     ("rtl", "a\u202eb".encode()), ("long_10k", b"n" * 10000), ("spaces", b"'a b  c'")]:
        t = mb.replace(b"- name: right_1", b"- name: " + val, 1).replace(b"name: paper_uvms", b"name: " + val, 1)
        t = t.replace(b"{name: horizontal_port,", b"{name: " + val + b",", 1)
        t = t.replace(b"name: right_link_1", b"name: " + val, 1).replace(b"- name: right\n", b"- name: " + val + b"\n", 1)
        plain = val.decode()
        if plain.startswith("'"):
            plain = plain[1:-1].replace("''", "'")
        mjcf(f"names_{tag}", t, xml_names=[plain])
        mjcf(f"names_{tag}_stdout", t, to_file=False, xml_names=[plain])
    mjcf("paper_default", None)
    mjcf("paper_default_stdout", None, to_file=False)
    mjcf("paper_fluid", None, extra=["--fluid"])
    mjcf("paper_no_gravity", None, extra=["--no-gravity"])
    mjcf("chain_2000", chain_model(2000))
    mjcf("chain_2000_fluid", chain_model(2000), extra=["--fluid"])
    mjcf("arms_300x1", chain_model(1, narms=300))
    mjcf("last_link_1mg", sub(M, "mass: 1.40", "mass: 1e-6", -1))
    mjcf("mass_1e308", sub(M, "mass: 104.52", "mass: 1e308"))
    mjcf("mass_1e-308", sub(M, "mass: 104.52", "mass: 1e-308"))
    mjcf("subnormal_tip", sub(M, "tip: [0.0, 0.0, 0.093]", "tip: [0.0, 0.0, 1e-320]"))
    mjcf("gravity_1e308", sub(M, "gravity: [0.0, 0.0, 9.81]", "gravity: [0.0, 0.0, 1e308]"))
    mjcf("density_1e308_fluid", sub(M, "fluid_density: 1000.0", "fluid_density: 1e308"), extra=["--fluid"])
    mjcf("bad_model_nan", sub(M, "mass: 104.52", "mass: .nan"), must_fail=True, names=["vehicle.mass"])
    mjcf("bad_model_fuzz", "!diame,!diameterre", must_fail=True)
    mjcf("bad_model_latin1", mb.replace(b"- name: right_1", b"- name: caf\xe9", 1), must_fail=True)
    for tag, ts, fail in [("zero", "0", True), ("negative", "-1", True), ("nan", "nan", True), ("inf", "inf", True),
                          ("1e-300", "1e-300", False), ("1e309", "1e309", True), ("text", "abc", True),
                          ("empty", "", True), ("1e300", "1e300", False)]:
        mjcf(f"timestep_{tag}", None, extra=["--timestep", ts], must_fail=fail, names=["--timestep", "timestep"])
    add(Case("mjcf", "out_under_file", ["export", "mjcf", "paper_uvms", "-o", "f/out.xml"],
             files={"f": "x"}, must_fail=True, names=["f/out.xml"]))
    add(Case("mjcf", "out_directory", ["export", "mjcf", "paper_uvms", "-o", "d"],
             setup=lambda d, c: (d / "d").mkdir(), must_fail=True, names=["d"]))
    add(Case("mjcf", "out_dev_null", ["export", "mjcf", "paper_uvms", "-o", "/dev/null"]))
    add(Case("mjcf", "out_dev_full", ["export", "mjcf", "paper_uvms", "-o", "/dev/full"],
             must_fail=True, names=["/dev/full"]))
    add(Case("mjcf", "out_missing_dir", ["export", "mjcf", "paper_uvms", "-o", "no/such/out.xml"],
             must_fail=True, names=["no/such/out.xml"]))
    add(Case("mjcf", "out_empty_name", ["export", "mjcf", "paper_uvms", "-o", ""],
             must_fail=True, names=["-o", "--out"]))

    # ---------------------------------------------------------------- scenario files
    def scen(name, text, must_fail=True, names=("s.yaml",), extra_files=None, out="out", args_extra=()):
        files = {"s.yaml": text}
        files.update(extra_files or {})
        args = ["run", "s.yaml", "--quiet"] + (["--out", out] if out else []) + list(args_extra)
        add(Case("scenario", name, args, files=files, must_fail=must_fail, names=list(names)))

    scen("syntax_unclosed", sub(S, "right: [-0.2, -0.5, -0.3]", "right: [-0.2, -0.5, -0.3"))
    scen("syntax_tab", sub(S, "  type: rac", "\ttype: rac"))
    scen("empty", "")
    scen("only_null", "~\n")
    scen("list_top", "- run\n")
    scen("two_documents", S + "\n---\nname: b\n")
    scen("tag_custom_duration", sub(S, "duration: 2.0", "duration: !custom 2.0"), names=["duration"])
    scen("tag_fuzz", "!diame,!diameterre")
    scen("deep_nesting", "x: " + "[" * 100000)
    scen("laughs", laughs + S)
    scen("huge_key_1mb", S + "\n" + big_keys(1 << 20) + ": 1\n")
    scen("huge_file_5mb", S + ("#" + "c" * 1000 + "\n") * 5200)
    scen("unknown_key", S + "\ncolour: blue\n", names=["colour"])
    scen("unknown_nested", sub(S, "  wdot_term: true", "  wdot_terms: true"), names=["wdot_terms"])
    scen("dup_key", S + "\nduration: 3.0\n", names=["duration"])
    for tag, old, new, fail, key in [
        ("step_1e-12", "step: 0.00625", "step: 1e-12", True, "step"),
        ("step_1e-300", "step: 0.00625", "step: 1e-300", True, "step"),
        ("step_zero", "step: 0.00625", "step: 0", True, "step"),
        ("step_negative", "step: 0.00625", "step: -0.00625", True, "step"),
        ("step_nan", "step: 0.00625", "step: .nan", True, "step"),
        ("step_above_period", "step: 0.00625", "step: 0.1", True, "step"),
        ("step_not_divisor", "step: 0.00625", "step: 0.007", True, "step"),
        ("duration_1e7", "duration: 2.0", "duration: 1e7", True, "duration"),
        ("duration_1e308", "duration: 2.0", "duration: 1e308", True, "duration"),
        ("duration_zero", "duration: 2.0", "duration: 0", True, "duration"),
        ("duration_negative", "duration: 2.0", "duration: -2", True, "duration"),
        ("duration_inf", "duration: 2.0", "duration: .inf", True, "duration"),
        ("duration_tiny", "duration: 2.0", "duration: 1e-300", False, "duration"),
        ("duration_string", "duration: 2.0", "duration: two", True, "duration"),
        ("current_1e5", "current: [0.0, 0.0, 0.0]", "current: [1e5, 0.0, 0.0]", False, "current"),
        ("current_1e308", "current: [0.0, 0.0, 0.0]", "current: [1e308, 0.0, 0.0]", False, "current"),
        ("current_nan", "current: [0.0, 0.0, 0.0]", "current: [.nan, 0.0, 0.0]", True, "current"),
        ("position_noise_1e300", "position_noise: 0.0005", "position_noise: 1e300", False, "position_noise"),
        ("attitude_noise_1e300", "attitude_noise: 0.0005", "attitude_noise: 1e300", False, "attitude_noise"),
        ("noise_negative", "position_noise: 0.0005", "position_noise: -1", True, "position_noise"),
        ("name_dotdot", "name: case1", "name: ../../x", True, "name"),
        ("name_slash", "name: case1", "name: a/b", True, "name"),
        ("name_abs", "name: case1", "name: /tmp/uvms_corpus_escape", True, "name"),
        ("name_dot", "name: case1", "name: '.'", True, "name"),
        ("name_empty", "name: case1", "name: ''", True, "name"),
        ("name_nul", "name: case1", 'name: "a\\0b"', True, "name"),
        ("name_long", "name: case1", "name: " + "n" * 300, True, "name"),
        ("seed_negative", "seed: 1", "seed: -1", True, "seed"),
        ("seed_2_64", "seed: 1", "seed: 18446744073709551616", True, "seed"),
        ("seed_max", "seed: 1", "seed: 18446744073709551615", False, "seed"),
        ("seed_float", "seed: 1", "seed: 1.5", True, "seed"),
        ("seed_huge", "seed: 1", "seed: " + "9" * 1000, True, "seed"),
        ("integrator_bad", "integrator: rk4", "integrator: rk5", True, "integrator"),
        ("controller_type_bad", "type: rac", "type: pid", True, "controller.type"),
        ("controller_type_list", "type: rac", "type: [rac]", True, "controller.type"),
        ("period_zero", "period: 0.05", "period: 0", True, "controller.period"),
        ("period_not_multiple", "period: 0.05", "period: 0.051", True, "controller.period"),
        ("delay_above_ten_periods", "delay: 0.0", "delay: 1.0", True, "controller.delay"),
        ("gamma_short", "gamma:  [0.025,", "gamma:  [", True, "controller.rac.gamma"),
        ("gamma_one", "gamma:  [0.025,", "gamma:  [1.0,", True, "controller.rac.gamma"),
        ("gamma_nan", "gamma:  [0.025,", "gamma:  [.nan,", True, "controller.rac.gamma"),
        ("lambda_negative", "lambda: [0.001,", "lambda: [-0.001,", True, "controller.rac.lambda"),
        ("kp_1e308", "kp: [40.0,", "kp: [1e308,", False, "controller.kinematic.kp"),
        ("servo_bw_zero", "servo_bandwidth_hz: 10.0", "servo_bandwidth_hz: 0", True, "servo_bandwidth_hz"),
        ("tracker_rate_1e308", "tracker_rate_hz: 60.0", "tracker_rate_hz: 1e308", False, "tracker_rate_hz"),
        ("tracker_rate_tiny", "tracker_rate_hz: 60.0", "tracker_rate_hz: 1e-300", False, "tracker_rate_hz"),
        ("latency_huge", "tracker_latency: 0.0", "tracker_latency: 1e300", False, "tracker_latency"),
        ("time_law_bad", "time_law: quintic", "time_law: cubic", True, "trajectory.time_law"),
        ("traj_duration_zero", "duration: 15.0", "duration: 0", True, "trajectory.duration"),
        ("traj_out_of_reach", "right: [-0.2, -0.5, -0.3]", "right: [-20, -0.5, -0.3]", True,
         "trajectory.displacement.right"),
        ("traj_missing_arm", "    left: [-0.2, 0.1, -0.2]\n", "", True, "trajectory.displacement"),
        ("traj_extra_arm", "    left: [-0.2, 0.1, -0.2]\n", "    left: [-0.2, 0.1, -0.2]\n    third: [0, 0, 0]\n",
         True, "third"),
        ("joint_angles_short", "joint_angles_deg: [0.0, -100.0, 100.0, 0.0, 100.0, -100.0]",
         "joint_angles_deg: [0.0, -100.0, 100.0, 0.0, 100.0]", True, "initial_state.joint_angles_deg"),
        ("joint_angles_1e308", "joint_angles_deg: [0.0, -100.0,", "joint_angles_deg: [1e308, -100.0,", False,
         "initial_state.joint_angles_deg"),
        ("bands_nan", "base_position: 0.05", "base_position: .nan", True, "bands.base_position"),
        ("late_after_negative", "late_after: 20.0", "late_after: -1", True, "bands.late_after"),
        ("base_limits_zero", "speed: 0.05", "speed: 0", True, "base_limits.speed"),
        ("model_missing_file", "model: paper_uvms", "model: nope.yaml", True, "model"),
        ("model_dev_zero", "model: paper_uvms", "model: /dev/zero", True, "model"),
        ("model_etc_passwd", "model: paper_uvms", "model: /etc/passwd", True, "model"),
        ("model_self", "model: paper_uvms", "model: s.yaml", True, "model"),
        ("model_directory", "model: paper_uvms", "model: .", True, "model"),
        ("model_list", "model: paper_uvms", "model: [paper_uvms]", True, "model"),
    ]:
        scen(f"{tag}", sub(S, old, new), must_fail=fail, names=[key])
        cases[-1].note = f"s.yaml is case1 (2 s) with {old!r} -> {new[:80]!r}"
    # the scenario's run name without --out: the default folder runs/<name> must stay inside runs/
    scen("name_dotdot_no_out", sub(S, "name: case1", "name: ../../x"), names=["name"], out=None)
    scen("name_ok_no_out", sub(S, "name: case1", "name: plain_name"), must_fail=False, out=None)
    # hostile models under a scenario (the plant must stay finite or stop with exit 3)
    for tag, old, new, which, fail in [
        ("last_link_1mg", "mass: 1.40", "mass: 1e-6", -1, False),
        ("last_link_1e-300", "mass: 1.40", "mass: 1e-300", -1, False),
        ("gravity_1e6", "gravity: [0.0, 0.0, 9.81]", "gravity: [0.0, 0.0, 1e6]", 0, False),
        ("gravity_1e308", "gravity: [0.0, 0.0, 9.81]", "gravity: [0.0, 0.0, 1e308]", 0, False),
        ("mass_1e308", "mass: 104.52", "mass: 1e308", 0, False),
        ("mass_1e-308", "mass: 104.52", "mass: 1e-308", 0, False),
        ("inertia_1e-308", "inertia: [2.4, 2.4, 2.4]", "inertia: [1e-308, 1e-308, 1e-308]", 0, False),
        ("density_1e308", "fluid_density: 1000.0", "fluid_density: 1e308", 0, False),
        ("model_current_1e5", "current: [0.0, 0.0, 0.0]", "current: [1e5, 0.0, 0.0]", 0, False),
        ("volume_1e308", "volume: 0.11332606302", "volume: 1e308", 0, False),
        ("curve_max_1e308", "max_voltage: 4.0", "max_voltage: 1e308", 0, False),
        ("servo_torque_1e308", "torque_limit: 3.8", "torque_limit: 1e308", 0, False),
        ("no_thrusters", "\nthrusters:\n", "\nthrusters: []\nthrusters_old:\n", 0, True),
        ("model_nan_mass", "mass: 104.52", "mass: .nan", 0, True),
    ]:
        mt = sub(M, old, new, which)
        if tag == "no_thrusters":
            mt = re.sub(r"\nthrusters_old:\n(  - .*\n)+", "\n", mt)
        scen(f"model_{tag}", sub(S, "model: paper_uvms", "model: m.yaml"), must_fail=fail,
             names=["model", "m.yaml"], extra_files={"m.yaml": mt})
    scen("case2_current_1e5", sub(S2, "current: [0.0, 0.0, 0.0]", "current: [1e5, 0.0, 0.0]"), must_fail=False)
    scen("kinematic_current_1e5", sub(sub(S, "type: rac", "type: kinematic"), "current: [0.0, 0.0, 0.0]",
                                       "current: [1e5, 0.0, 0.0]"), must_fail=False)
    scen("torque_mode_gravity_1e6", sub(sub(S, "joint_mode: velocity", "joint_mode: torque"), "model: paper_uvms",
                                        "model: m.yaml"), must_fail=False,
         extra_files={"m.yaml": sub(M, "gravity: [0.0, 0.0, 9.81]", "gravity: [0.0, 0.0, 1e6]")},
         names=["s.yaml"])
    add(Case("scenario", "file_dev_zero", ["run", "/dev/zero", "--out", "out", "--quiet"], must_fail=True,
             names=["/dev/zero"]))
    add(Case("scenario", "file_fifo", ["run", "f.yaml", "--out", "out", "--quiet"], must_fail=True,
             setup=lambda d, c: os.mkfifo(d / "f.yaml"), names=["f.yaml"]))
    add(Case("scenario", "file_directory", ["run", "dir", "--out", "out", "--quiet"], must_fail=True,
             setup=lambda d, c: (d / "dir").mkdir(), names=["dir"]))
    add(Case("scenario", "file_etc_passwd", ["run", "/etc/passwd", "--out", "out", "--quiet"], must_fail=True,
             names=["/etc/passwd"]))
    add(Case("scenario", "file_binary", ["run", "b.yaml", "--out", "out", "--quiet"], must_fail=True,
             files={"b.yaml": bytes((i * 31 + 7) % 256 for i in range(20000))}, names=["b.yaml"]))
    add(Case("scenario", "file_model_yaml_as_scenario", ["run", "m.yaml", "--out", "out", "--quiet"],
             must_fail=True, files={"m.yaml": M}, names=["m.yaml"]))

    # ---------------------------------------------------------------- --set overrides
    def ovr(name, sets, must_fail=True, names=None, out="out", files=None, base=("case1",)):
        args = ["run"] + list(base) + ["--quiet"] + (["--out", out] if out else []) + ["--set", "duration=2"]
        for s in sets:
            args += ["--set", s]
        if names is None:
            k = sets[-1].split("=", 1)[0].strip()
            names = ["--set", k[:60]] if k else ["--set"]
        add(Case("set", name, args, must_fail=must_fail, names=names, files=files))

    for tag, s, fail in [
        ("step_1e-12", "step=1e-12", True), ("step_1e-300", "step=1e-300", True),
        ("step_subnormal", "step=4.9e-324", True), ("duration_1e7", "duration=1e7", True),
        ("duration_1e308", "duration=1e308", True), ("duration_nan", "duration=.nan", True),
        ("duration_nan_plain", "duration=nan", True), ("duration_hex", "duration=0x10", True),
        ("current_1e5", "current=[1e5,0,0]", False), ("current_1e300", "current=[1e300,1e300,1e300]", False),
        ("position_noise_1e300", "sensors.position_noise=1e300", False),
        ("attitude_noise_1e300", "sensors.attitude_noise=1e300", False),
        ("encoder_1e300", "sensors.encoder_resolution=1e300", False),
        ("velocity_filter_1e308", "sensors.velocity_filter_hz=1e308", False),
        ("thruster_tau_1e308", "actuators.thruster_time_constant=1e308", False),
        ("servo_integral_1e308", "actuators.servo_integral_hz=1e308", False),
        ("added_mass_scale_1e308", "controller.added_mass_scale=1e308", False),
        ("drag_scale_1e-308", "controller.drag_scale=1e-308", False),
        ("sr_threshold_1e308", "controller.rac.sr_threshold=1e308", False),
        ("momentum_filter_1e308", "controller.rac.momentum_filter_hz=1e308", False),
        ("kp_1e308", "controller.kinematic.kp=[1e308,1e308,1e308,1e308,1e308,1e308]", False),
        ("kinematic_joint_gain_1e308", "controller.kinematic.joint_gain=1e308", False),
        ("name_dotdot", "name=../../x", True), ("name_abs", "name=/tmp/uvms_corpus_escape", True),
        ("gamma_idx_huge", "controller.rac.gamma[99999999999999999999]=0.1", True),
        ("gamma_idx_big", "controller.rac.gamma[99999]=0.1", True),
        ("gamma_idx_18", "controller.rac.gamma[18]=0.1", True),
        ("gamma_idx_negative", "controller.rac.gamma[-1]=0.1", True),
        ("gamma_idx_empty", "controller.rac.gamma[]=0.1", True),
        ("gamma_idx_hex", "controller.rac.gamma[0x1]=0.1", True),
        ("gamma_idx_float", "controller.rac.gamma[1.5]=0.1", True),
        ("gamma_idx_space", "controller.rac.gamma[ 1]=0.1", True),
        ("gamma_idx_unclosed", "controller.rac.gamma[1=0.1", True),
        ("gamma_idx_double", "controller.rac.gamma[0][0]=0.1", True),
        ("gamma_idx_on_map", "controller.rac[0]=0.1", True),
        ("gamma_idx_on_scalar", "duration[0]=1", True),
        ("gamma_idx_ok", "controller.rac.gamma[6]=0.07", False),
        # one argument is at most 128 KiB on Linux (MAX_ARG_STRLEN): 120 000 bytes stand for "1 MB"
        ("key_120k", "k" * 120000 + "=1", True), ("value_120k", "name=" + "n" * 120000, True),
        ("value_120k_number", "duration=" + "1" * 120000, True),
        ("value_120k_list", "current=[" + ",".join(["0"] * 40000) + "]", True),
        ("unknown_key", "controller.rac.wdot=true", True), ("unknown_top", "colour=blue", True),
        ("no_equals", "duration", True), ("empty_key", "=5", True), ("empty_value", "duration=", True),
        ("double_equals", "duration==2", True), ("leading_dot", ".duration=2", True),
        ("trailing_dot", "duration.=2", True), ("double_dot", "controller..period=0.05", True),
        ("through_value", "controller.period.x=1", True), ("value_not_yaml", "duration=[1,", True),
        ("value_custom_tag", "duration=!custom 2", True), ("value_fuzz_tag", "duration=!diame,!diameterre", True),
        ("value_deep", "duration=" + "[" * 100000, True), ("value_laughs", "description=" + "{a: &a [x,x,x,x,x,x,x,x], "
                                                                                       "b: [*a,*a,*a,*a,*a,*a,*a,*a]}", True),
        ("value_two_docs", "duration=2\n---\n3", True), ("value_nul", "name=a\x01b", True),
        ("value_latin1", "name=caf\udce9", True),
        ("controller_null", "controller=null", False), ("controller_empty_map", "controller={}", False),
        ("controller_list", "controller=[]", True), ("initial_state_scalar", "initial_state=5", True),
        ("seed_2_64", "seed=18446744073709551616", True), ("seed_1e3", "seed=1e3", True),
        ("seed_negative", "seed=-1", True), ("seed_quoted", "seed='1'", True),
        ("bands_string", "bands=high", True), ("bands_inf", "bands.tip_position=.inf", True),
        ("integrator_bad", "integrator=euler", True), ("period_tiny", "controller.period=1e-300", True),
        ("delay_negative", "controller.delay=-0.01", True),
        ("traj_displacement_nan", "trajectory.displacement.right=[.nan,0,0]", True),
        ("traj_displacement_extra", "trajectory.displacement.third=[0,0,0]", True),
        ("traj_start_1e308", "trajectory.start=1e308", False),
        ("joint_angles_long", "initial_state.joint_angles=[0,0,0,0,0,0,0]", True),
        ("model_etc_passwd", "model=/etc/passwd", True), ("model_dev_zero", "model=/dev/zero", True),
        ("model_missing", "model=nope.yaml", True), ("model_dir", "model=/tmp", True),
        ("model_empty", "model=", True), ("model_number", "model=5", True),
    ]:
        ovr(tag, [s], must_fail=fail)
    ovr("model_fifo", ["model=fifo.yaml"], names=["fifo.yaml"])
    cases[-1].setup = lambda d, c: os.mkfifo(d / "fifo.yaml")
    ovr("model_huge", ["model=big.yaml"], names=["big.yaml"], files={"big.yaml": M + ("#" + "c" * 1000 + "\n") * 5200})
    ovr("model_fuzz", ["model=f.yaml"], names=["f.yaml"], files={"f.yaml": "!diame,!diameterre"})
    ovr("model_no_thrusters", ["model=m.yaml"], names=["m.yaml", "model"], files={"m.yaml": re.sub(
        r"\nthrusters:\n(  - .*\n)+", "\nthrusters: []\n", M)})
    ovr("model_1mg_link", ["model=m.yaml"], must_fail=False, files={"m.yaml": sub(M, "mass: 1.40", "mass: 1e-6", -1)})
    ovr("kinematic_no_thrusters", ["controller.type=kinematic", "model=m.yaml"], names=["m.yaml", "model"],
        files={"m.yaml": re.sub(r"\nthrusters:\n(  - .*\n)+", "\nthrusters: []\n", M)})
    ovr("name_dotdot_no_out", ["name=../../x"], out=None)
    ovr("case2_position_noise_1e300", ["sensors.position_noise=1e300"], must_fail=False, base=("case2",))
    ovr("case2_current_1e5", ["current=[1e5,0,0]"], must_fail=False, base=("case2",))
    ovr("torque_mode_noise_1e300", ["controller.rac.joint_mode=torque", "sensors.position_noise=1e300"],
        must_fail=False)
    ovr("momentum_estimator_current_1e5", ["controller.rac.sdot_estimator=momentum_difference",
                                           "current=[1e5,0,0]"], must_fail=False)
    ovr("clamp_base_noise_1e300", ["controller.rac.clamp_base=true", "sensors.position_noise=1e300"],
        must_fail=False)
    ovr("rk6_current_1e5", ["integrator=rk6", "current=[1e5,0,0]"], must_fail=False)
    ovr("thousand_overrides", ["duration=2"] * 1000, must_fail=False)

    # ---------------------------------------------------------------- state files
    def state(name, text, must_fail=True, names=("st.json",), model="paper_uvms", extra=(), files=None):
        f = {"st.json": text}
        f.update(files or {})
        add(Case("state", name, ["dynamics", model, "--state", "st.json"] + list(extra), files=f,
                 must_fail=must_fail, names=list(names)))

    GS = {"base_position": [0, 0, 0], "base_rpy_deg": [0, 0, 0],
          "joint_angles_deg": [0, -100, 100, 0, 100, -100], "joint_velocities": [0] * 6,
          "base_velocity": [0.05, 0, 0, 0, 0, 0]}

    def st(**kw):
        d = dict(GS)
        for k, v in kw.items():
            if v is None:
                d.pop(k, None)
            else:
                d[k] = v
        return json.dumps(d)

    G = st()
    state("good", G, must_fail=False)
    state("syntax_truncated", G[:-5])
    state("syntax_trailing_comma", G[:-1] + ",}")
    state("syntax_single_quotes", G.replace('"', "'"))
    state("syntax_comment", "// state\n" + G)
    state("syntax_trailing_garbage", G + " x")
    state("syntax_two_objects", G + G)
    state("syntax_empty", "")
    state("syntax_whitespace", "   \n")
    state("syntax_bom", "\ufeff" + G, must_fail=False)
    state("syntax_latin1", G.replace('"base_position"', '"base_position", "caf\xe9": 1').encode("latin-1"))
    state("syntax_nul", G[:10] + "\0" + G[10:])
    state("syntax_top_array", "[" + G + "]")
    state("syntax_top_number", "5")
    state("syntax_top_null", "null")
    state("syntax_yaml_instead", "base_position: [0, 0, 0]\n")
    for tag, rep in [("1e999", "1e999"), ("neg_1e999", "-1e999"), ("NaN", "NaN"), ("Infinity", "Infinity"),
                     ("neg_Infinity", "-Infinity"), ("nan_string", '"nan"'), ("null", "null"), ("true", "true"),
                     ("hex", "0x10"), ("leading_zero", "01"), ("plus", "+1"), ("1e-999", "1e-999"),
                     ("huge_digits", "1" * 100000), ("dot", "1."), ("string_number", '"0.05"')]:
        fail = tag not in ("1e-999",)
        # a value JSON can hold must be reported at its key; a JSON syntax error at its file and line
        key = ["base_velocity"] if tag in ("nan_string", "null", "true", "string_number") else ["st.json:1:"]
        state(f"num_{tag}", G.replace("0.05", rep, 1), must_fail=fail, names=key)
    state("deep_array_100k", "[" * 100000)
    state("deep_object_100k", '{"a":' * 100000)
    state("deep_in_key", G[:-1] + ', "base_velocity_x": ' + "[" * 50000 + "]" * 50000 + "}",
          names=["base_velocity_x", "st.json"])
    state("huge_key_1mb", G[:-1] + ', "' + "k" * (1 << 20) + '": 1}')
    state("huge_string_1mb", st(base_position="p" * (1 << 20)), names=["base_position"])
    state("huge_array_1m", st(base_position=[0] * 1000000), names=["base_position"])
    state("huge_file_5mb", G + " " * (5 << 20))
    for tag, kw, key in [
        ("angles_short", {"joint_angles_deg": [0, -100, 100, 0, 100]}, "joint_angles_deg"),
        ("angles_long", {"joint_angles_deg": [0] * 7}, "joint_angles_deg"),
        ("angles_empty", {"joint_angles_deg": []}, "joint_angles_deg"),
        ("angles_nested", {"joint_angles_deg": [[0]] * 6}, "joint_angles_deg"),
        ("velocities_short", {"joint_velocities": [0] * 5}, "joint_velocities"),
        ("base_velocity_7", {"base_velocity": [0] * 7}, "base_velocity"),
        ("position_2", {"base_position": [0, 0]}, "base_position"),
        ("position_object", {"base_position": {"x": 0}}, "base_position"),
        ("quat_and_rpy", {"base_quaternion": [1, 0, 0, 0]}, "base_"),
        ("quat_zero", {"base_rpy_deg": None, "base_quaternion": [0, 0, 0, 0]}, "base_quaternion"),
        ("quat_non_unit", {"base_rpy_deg": None, "base_quaternion": [2, 0, 0, 0]}, "base_quaternion"),
        ("quat_nan", {"base_rpy_deg": None, "base_quaternion": [1, 0, 0, float("nan")]}, "base_quaternion"),
        ("no_attitude", {"base_rpy_deg": None}, "base_"),
        ("both_angle_spellings", {"joint_angles": [0] * 6}, "joint_angles"),
        ("missing_velocities", {"joint_velocities": None}, "joint_velocities"),
        ("unknown_key", {"colour": "blue"}, "colour"),
        ("u_short", {"u": [0] * 11}, "u"),
        ("u_strings", {"u": ["0"] * 12}, "u"),
        ("velocity_1e308", {"base_velocity": [1e308, 0, 0, 0, 0, 0]}, "base_velocity"),
        ("velocity_1e200", {"base_velocity": [1e200, 1e200, 1e200, 1e200, 1e200, 1e200]}, "base_velocity"),
        ("joint_vel_1e308", {"joint_velocities": [1e308] * 6}, "joint_velocities"),
        ("position_1e308", {"base_position": [1e308, 1e308, 1e308]}, "base_position"),
        ("rpy_1e308", {"base_rpy_deg": [1e308, 0, 0]}, "base_rpy_deg"),
        ("angles_1e308", {"joint_angles_deg": [1e308] * 6}, "joint_angles_deg"),
        ("u_1e308", {"u": [1e308] * 12}, "u"),
    ]:
        text = st(**kw).replace("NaN", "NaN")
        fail = tag not in ("velocity_1e308", "velocity_1e200", "joint_vel_1e308", "position_1e308", "rpy_1e308",
                           "angles_1e308", "u_1e308")
        state(f"field_{tag}", text, must_fail=fail, names=[key] + (["st.json:1:"] if "nan" in tag else []))
    state("dup_key", G[:-1] + ', "base_position": [1, 1, 1]}', names=["base_position"])
    for tag, text, fail in [("u_good_list", json.dumps([0] * 12), False), ("u_good_object", json.dumps({"u": [0] * 12}), False),
                            ("u_short", json.dumps([0] * 5), True), ("u_nan", "[" + ",".join(["NaN"] * 12) + "]", True),
                            ("u_1e999", "[" + ",".join(["1e999"] * 12) + "]", True),
                            ("u_object_extra", json.dumps({"u": [0] * 12, "v": 1}), True),
                            ("u_deep", "[" * 100000, True), ("u_empty", "", True)]:
        add(Case("state", f"ufile_{tag}", ["dynamics", "paper_uvms", "--state", "st.json", "--u", "u.json"],
                 files={"st.json": G, "u.json": text}, must_fail=fail, names=["u.json"]))
    for tag, p, setup in [("dev_zero", "/dev/zero", None), ("fifo", "ff.json", lambda d, c: os.mkfifo(d / "ff.json")),
                          ("directory", "dd", lambda d, c: (d / "dd").mkdir()), ("etc_passwd", "/etc/passwd", None),
                          ("missing", "nope.json", None), ("dev_null", "/dev/null", None)]:
        add(Case("state", f"file_{tag}", ["dynamics", "paper_uvms", "--state", p], setup=setup, must_fail=True,
                 names=[Path(p).name]))
        add(Case("state", f"ufile_file_{tag}", ["dynamics", "paper_uvms", "--state", "st.json", "--u", p],
                 files={"st.json": G}, setup=setup, must_fail=True, names=[Path(p).name]))
    # hostile models with a good state
    for tag, old, new, which in [("last_link_1mg", "mass: 1.40", "mass: 1e-6", -1),
                                 ("mass_1e308", "mass: 104.52", "mass: 1e308", 0),
                                 ("gravity_1e308", "gravity: [0.0, 0.0, 9.81]", "gravity: [0.0, 0.0, 1e308]", 0),
                                 ("inertia_1e-308", "inertia: [2.4, 2.4, 2.4]", "inertia: [1e-308, 1e-308, 1e-308]", 0),
                                 ("density_1e308", "fluid_density: 1000.0", "fluid_density: 1e308", 0),
                                 ("current_1e300", "current: [0.0, 0.0, 0.0]", "current: [1e300, 0.0, 0.0]", 0)]:
        state(f"model_{tag}", G, must_fail=False, model="m.yaml", files={"m.yaml": sub(M, old, new, which)},
              names=["m.yaml"])
    ch = chain_model(2000)
    ch = chain_model(300)
    state("model_chain_300", json.dumps({"base_position": [0, 0, 0], "base_rpy": [0, 0, 0],
                                         "joint_angles": [0.01] * 300, "joint_velocities": [0.01] * 300,
                                          "base_velocity": [0.05, 0, 0, 0, 0, 0]}),
          must_fail=False, model="m.yaml", files={"m.yaml": ch})
    state("model_chain_300_short_state", G, model="m.yaml", files={"m.yaml": ch}, names=["joint_angles_deg"])

    # ---------------------------------------------------------------- output folders and lost results
    def outc(name, args, must_fail=True, names=None, setup=None, prior=None, cleanup=None, files=None, note=""):
        add(Case("out", name, args, must_fail=must_fail, names=names or [], setup=setup, prior=prior,
                 cleanup=cleanup, files=files, note=note))
    R = ["run", "case1", "--quiet", "--set", "duration=2"]
    outc("out_is_file", R + ["--out", "f"], files={"f": "x"}, names=["f"])
    outc("out_under_file", R + ["--out", "f/sub"], files={"f": "x"}, names=["f/sub", "f"])
    outc("out_dev_null", R + ["--out", "/dev/null"], names=["/dev/null"])
    outc("out_proc", R + ["--out", "/proc/self/uvms_out"], names=["/proc/self/uvms_out"])
    outc("out_empty", R + ["--out", ""], must_fail=False, note="an empty --out is taken as not given")
    outc("out_long_component", R + ["--out", "o" * 300], names=["ooooo", "--out"])
    outc("out_nested_new", R + ["--out", "a/b/c/d"], must_fail=False)
    outc("out_readonly", R + ["--out", "ro"], setup=_setup_readonly, cleanup=_cleanup_readonly, names=["ro"],
         note="chattr +i (root is not stopped by chmod)")
    outc("out_full_disk_prior", R + ["--out", "out"], prior="out", setup=_setup_full_disk, cleanup=_cleanup_mount,
         names=["out"], note="a 64 KiB tmpfs holding the previous run: the new one cannot fit")
    outc("lost_bad_scenario_prior", ["run", "s.yaml", "--quiet", "--out", "out"], prior="out",
         files={"s.yaml": sub(S, "step: 0.00625", "step: -1")}, names=["step"])
    outc("lost_bad_set_prior", R + ["--out", "out", "--set", "step=1e-12"], prior="out", names=["step"])
    outc("lost_unknown_key_prior", R + ["--out", "out", "--set", "colour=1"], prior="out", names=["colour"])
    outc("lost_nonfinite_prior", R + ["--out", "out", "--set", "current=[1e5,0,0]"], prior="out", must_fail=False)
    outc("lost_noise_prior", R + ["--out", "out", "--set", "sensors.position_noise=1e300"], prior="out",
         must_fail=False)
    outc("lost_summary_is_dir_prior", R + ["--out", "out"], prior="out", setup=_setup_summary_dir,
         names=["summary.json", "out"])
    outc("lost_log_is_dir_prior", R + ["--out", "out"], prior="out", setup=_setup_log_dir,
         names=["log.csv", "out"])
    outc("lost_partial_is_dir_prior", R + ["--out", "out", "--set", "current=[1e5,0,0]"], prior="out",
         setup=lambda d, c: (d / "out" / "log.partial.csv").mkdir(), names=["log.partial.csv", "out"],
         must_fail=False)
    outc("log_symlink_victim", R + ["--out", "out"], must_fail=False,
         setup=lambda d, c: ((d / "out").mkdir(), _write(d.parent / "victim.csv", "keep\n"),
                             os.symlink("../../victim.csv", d / "out" / "log.csv")),
         note="a log.csv that is a symbolic link must be replaced, not written through")
    outc("summary_symlink_victim", R + ["--out", "out"], must_fail=False,
         setup=lambda d, c: ((d / "out").mkdir(), _write(d.parent / "victim.json", "keep\n"),
                             os.symlink("../../victim.json", d / "out" / "summary.json")))
    outc("out_symlink_to_file", R + ["--out", "lnk"], setup=lambda d, c: (_write(d / "t", "x"),
                                                                          os.symlink("t", d / "lnk")),
         names=["lnk"])
    outc("good_run_over_prior", R + ["--out", "out"], prior="out", must_fail=False)

    # ---------------------------------------------------------------- signals on a long run
    for s in (signal.SIGINT, signal.SIGTERM):
        add(Case("signal", s.name.lower(), ["run", "case1", "--quiet", "--out", "out", "--set", "duration=100000"],
                 prior="out", sig=s, sig_delay=1.0, timeout=30))
    # a signal must stop the run whatever it is busy with (here a pose tracker at the most samples
    # per step a scenario may ask: 100 per 6.25 ms step)
    add(Case("signal", "sigterm_busy_tracker", ["run", "case1", "--quiet", "--out", "out", "--set", "duration=100000",
                                                "--set", "sensors.tracker_rate_hz=16000"],
             prior="out", sig=signal.SIGTERM, sig_delay=1.0, timeout=10))

    # ---------------------------------------------------------------- uvms plot
    def plot(name, mutate=None, args=None, must_fail=True, names=None, setup=None, timeout=10):
        def st_(d, c, mutate=mutate, setup=setup):
            run = d / "run"
            shutil.copytree(c["prior"], run)
            if mutate:
                mutate(run)
            if setup:
                setup(d, c)
        add(Case("plot", name, args or ["plot", "run", "--out", "figs"], setup=st_, must_fail=must_fail,
                 names=names if names is not None else ["run/"], timeout=timeout,
                 inputs=["run/log.csv", "run/summary.json"]))

    def edit_log(fn):
        def m(run):
            lines = (run / "log.csv").read_text().splitlines(keepends=True)
            (run / "log.csv").write_text("".join(fn(lines)))
        return m

    def set_cell(lines, row, col, val):
        cells = lines[row].rstrip("\n").split(",")
        cells[col] = val
        lines[row] = ",".join(cells) + "\n"
        return lines

    def edit_summary(fn):
        def m(run):
            d = json.loads((run / "summary.json").read_text())
            out = fn(d)
            (run / "summary.json").write_text(out if isinstance(out, str) else json.dumps(d))
        return m

    plot("no_log", lambda r: (r / "log.csv").unlink(), names=["log.csv"])
    plot("no_summary", lambda r: (r / "summary.json").unlink(), names=["summary.json"])
    plot("empty_log", lambda r: (r / "log.csv").write_text(""), names=["log.csv"])
    plot("header_only", edit_log(lambda l: l[:1]), names=["log.csv"])
    plot("nan_first_row", edit_log(lambda l: set_cell(l, 1, 19, "nan")), names=["log.csv"])
    plot("inf_first_row", edit_log(lambda l: set_cell(l, 1, 1, "inf")), names=["log.csv"])
    plot("nan_mid_row", edit_log(lambda l: set_cell(l, 20, 19, "nan")), must_fail=False, timeout=40)
    plot("inf_mid_rows", edit_log(lambda l: [set_cell(l, i, 1, "-inf") for i in range(15, len(l))][-1]),
         must_fail=False, timeout=40)
    plot("truncated_last_row", lambda r: (r / "log.csv").write_bytes((r / "log.csv").read_bytes()[:-37]),
         names=["log.csv"])
    plot("truncated_mid_header", lambda r: (r / "log.csv").write_text("t_s,thrust_fx_N,thr"), names=["log.csv"])
    plot("extra_cell", edit_log(lambda l: l[:5] + [l[5].rstrip("\n") + ",1\n"] + l[6:]), names=["log.csv"])
    plot("not_number_cell", edit_log(lambda l: set_cell(l, 3, 2, "1.5x")), names=["log.csv"])
    plot("huge_cell", edit_log(lambda l: set_cell(l, 3, 2, "1" * 100000)), names=["log.csv"])
    plot("nul_in_log", edit_log(lambda l: set_cell(l, 3, 2, "1\x002")), names=["log.csv"])
    plot("crlf_log", edit_log(lambda l: [x.replace("\n", "\r\n") for x in l]), must_fail=False, timeout=40)
    plot("bad_header", edit_log(lambda l: ["time," + l[0].split(",", 1)[1]] + l[1:]), names=["log.csv"])
    plot("missing_column", edit_log(lambda l: [",".join(x.rstrip("\n").split(",")[:-40]) + "\n" for x in l]),
         names=["log.csv"])
    plot("log_binary", lambda r: (r / "log.csv").write_bytes(bytes(range(256)) * 100), names=["log.csv"])
    plot("log_fifo", lambda r: ((r / "log.csv").unlink(), os.mkfifo(r / "log.csv")), names=["log.csv"])
    plot("log_dev_zero", lambda r: ((r / "log.csv").unlink(), os.symlink("/dev/zero", r / "log.csv")),
         names=["log.csv"])
    plot("log_sparse_3gb", lambda r: os.truncate(r / "log.csv", 3 << 30), names=["log.csv"])
    plot("summary_nan", edit_summary(lambda d: json.dumps(d).replace('"rows": ', '"rows": NaN, "x_rows": ', 1)),
         names=["summary.json"])
    plot("summary_band_nan", edit_summary(lambda d: json.dumps(d).replace('"base_position": 0.05',
                                                                          '"base_position": NaN')),
         names=["summary.json"])
    plot("summary_not_json", lambda r: (r / "summary.json").write_text("{rows: 1"), names=["summary.json"])
    plot("summary_empty", lambda r: (r / "summary.json").write_text(""), names=["summary.json"])
    plot("summary_array", lambda r: (r / "summary.json").write_text("[]"), names=["summary.json"])
    plot("summary_no_bands", edit_summary(lambda d: d.pop("bands")), names=["summary.json", "bands"])
    plot("summary_bands_list", edit_summary(lambda d: d.__setitem__("bands", [1, 2])), names=["summary.json", "bands"])
    def odd_summary(d):  # documented: a band that is not a number is "not stated"; a model that
        d["bands"]["tip_position"] = "high"  # cannot be loaded gives the built-in one, with a warning
        d["settings"]["model"] = "/etc/passwd"
    plot("summary_odd_but_drawable", edit_summary(odd_summary), must_fail=False, timeout=40)
    plot("summary_settings_number", edit_summary(lambda d: d.__setitem__("settings", 5)),
         names=["summary.json", "settings"], must_fail=False, timeout=40)
    plot("summary_deep", lambda r: (r / "summary.json").write_text("[" * 100000), names=["summary.json"])
    plot("summary_1e999_band", edit_summary(lambda d: json.dumps(d).replace('"base_position": 0.05',
                                                                       '"base_position": 1e999')),
         names=["summary.json"])
    plot("prefix_dotdot", args=["plot", "run", "--out", "figs", "--prefix", "../../x"], names=["--prefix"])
    plot("prefix_abs", args=["plot", "run", "--out", "figs", "--prefix", "/tmp/x"], names=["--prefix"])
    plot("prefix_dots", args=["plot", "run", "--out", "figs", "--prefix", ".."], names=["--prefix"])
    plot("prefix_backslash", args=["plot", "run", "--out", "figs", "--prefix", "a\\b"], names=["--prefix"])
    plot("prefix_300", args=["plot", "run", "--out", "figs", "--prefix", "p" * 300], names=["--prefix"])
    plot("format_gif", args=["plot", "run", "--format", "gif"], names=["--format"])
    plot("two_dirs_no_out", args=["plot", "run", "run"], names=["--out"])
    plot("dir_missing", args=["plot", "nope"], names=["nope"])
    plot("dir_is_file", args=["plot", "f"], setup=lambda d, c: _write(d / "f", "x"), names=["f"])
    plot("out_is_file", args=["plot", "run", "--out", "f"], setup=lambda d, c: _write(d / "f", "x"), names=["f"])
    plot("empty_dir", args=["plot", "e"], setup=lambda d, c: (d / "e").mkdir(), names=["e/", "e"])
    plot("dir_dev_null", args=["plot", "/dev/null"], names=["/dev/null"])

    # ---------------------------------------------------------------- command line
    for tag, args in [("no_command", []), ("unknown_command", ["fly"]), ("run_set_missing", ["run", "--set"]),
                      ("unknown_option", ["run", "--frobnicate"]), ("model_missing_sub", ["model"]),
                      ("export_no_model", ["export", "mjcf"]), ("export_unknown_format", ["export", "urdf", "paper_uvms"]),
                      ("dynamics_no_state", ["dynamics", "paper_uvms"]), ("two_scenarios", ["run", "case1", "case2"]),
                      ("huge_argument", ["run", "x" * 100000]), ("version_extra", ["--version", "x"]),
                      ("check_two_models", ["model", "check", "a", "b"]), ("plot_nothing", ["plot"])]:
        add(Case("cli", tag, args, must_fail=tag != "version_extra", names=[]))
    return cases


# --------------------------------------------------------------------------------------------
# setups that need care (and undo)


def _touch(p):
    p.write_bytes(b"")
    return p


def _write(p, text):
    Path(p).write_text(text)


def _setup_readonly(d, ctx):
    ro = d / "ro"
    ro.mkdir()
    if subprocess.run(["chattr", "+i", str(ro)], capture_output=True).returncode == 0:
        return
    if os.geteuid() != 0:
        ro.chmod(0o555)
        return
    raise SkipCase("cannot make a folder read-only for root (no chattr +i)")


def _cleanup_readonly(d):
    subprocess.run(["chattr", "-i", str(d / "ro")], capture_output=True)
    (d / "ro").chmod(0o755)


def _setup_full_disk(d, ctx):
    out = d / "out"
    shutil.rmtree(out)
    out.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(out)],
                                           capture_output=True).returncode != 0:
        raise SkipCase("cannot mount a small tmpfs (needs root)")
    for f in Path(ctx["prior"]).iterdir():
        shutil.copy2(f, out / f.name)


def _cleanup_mount(d):
    out = d / "out"
    if os.path.ismount(out):
        subprocess.run(["umount", str(out)], capture_output=True)


def _setup_summary_dir(d, ctx):
    (d / "out" / "summary.json").unlink()
    (d / "out" / "summary.json").mkdir()


def _setup_log_dir(d, ctx):
    (d / "out" / "log.csv").unlink()
    (d / "out" / "log.csv").mkdir()


class SkipCase(Exception):
    pass


# --------------------------------------------------------------------------------------------
# checks


class Bad(Exception):
    pass


def strict_json(text, what):
    def const(name):
        raise Bad(f"{what}: non-finite JSON constant {name}")

    def flt(s):
        v = float(s)
        if not math.isfinite(v):
            raise Bad(f"{what}: number {s[:30]} is not finite")
        return v
    try:
        return json.loads(text, parse_constant=const, parse_float=flt)
    except Bad:
        raise
    except ValueError as e:
        raise Bad(f"{what}: not valid JSON ({e})")


def check_log(path):
    """Returns the number of data rows; raises Bad on a bad log."""
    with open(path, "r", encoding="utf-8", errors="strict") as f:
        header = f.readline().rstrip("\n").split(",")
        if header[0] != "t_s":
            raise Bad(f"{path.name}: header does not start with t_s")
        rows = 0
        for lineno, line in enumerate(f, 2):
            cells = line.rstrip("\n").split(",")
            if len(cells) != len(header):
                raise Bad(f"{path.name}:{lineno}: {len(cells)} cells, header has {len(header)}")
            for c, v in zip(header, cells):
                try:
                    x = float(v)
                except ValueError:
                    raise Bad(f"{path.name}:{lineno}: column {c}: {v[:30]!r} is not a number")
                if not math.isfinite(x):
                    raise Bad(f"{path.name}:{lineno}: column {c}: {v} (non-finite in a run that exited 0)")
            rows += 1
    return rows


def check_run_dir(out, partial=False):
    log = out / ("log.partial.csv" if partial else "log.csv")
    summ = out / ("summary.partial.json" if partial else "summary.json")
    if not log.is_file() or not summ.is_file():
        raise Bad(f"missing {log.name} or {summ.name} in {out.name}/")
    if partial:
        rows = sum(1 for _ in open(log, "rb")) - 1
        s = strict_json(summ.read_text(), summ.name)  # JSON has no NaN: null stands for one
    else:
        rows = check_log(log)
        s = strict_json(summ.read_text(), summ.name)
    if not isinstance(s, dict) or s.get("rows") != rows:
        raise Bad(f"{summ.name} says rows={s.get('rows') if isinstance(s, dict) else '?'}, "
                  f"{log.name} has {rows}")
    if rows == 0 and not partial:
        raise Bad(f"{log.name}: a run accepted with 0 rows")
    return rows


def check_xml(data, what, names=()):
    try:
        root = ET.fromstring(data)
        xml.dom.minidom.parseString(data)
    except Exception as e:  # expat errors
        raise Bad(f"{what}: not well-formed XML ({str(e)[:120]})")
    if root.tag != "mujoco":
        raise Bad(f"{what}: root element is <{root.tag}>, not <mujoco>")
    values = {v for el in root.iter() for v in el.attrib.values()}
    for n in names:
        if n not in values:
            raise Bad(f"{what}: no attribute holds the name {n[:40]!r} (escaped wrongly?)")
    for el in root.iter():
        for k, v in el.attrib.items():
            if re.search(r"(?i)\b-?(nan|inf|infinity)\b", v):
                raise Bad(f"{what}: <{el.tag} {k}=\"{v[:40]}\">: non-finite number")


def snapshot(root, skip):
    snap = {}
    for dirpath, dirnames, filenames in os.walk(root):
        p = Path(dirpath)
        if any(p == s or s in p.parents for s in skip):
            dirnames[:] = []
            continue
        for n in dirnames + filenames:
            q = p / n
            if any(q == s or s in q.parents for s in skip):
                continue
            try:
                st = os.lstat(q)
            except OSError:
                continue
            if stat.S_ISDIR(st.st_mode):  # a folder changes when the output folder is made in it
                if any(q in s.parents for s in skip):
                    continue
                snap[str(q.relative_to(root))] = ("dir",)
            else:
                snap[str(q.relative_to(root))] = (st.st_mode, st.st_size, st.st_mtime_ns)
    return snap


def digest(p):
    p = Path(p)
    if p.is_symlink() or not p.exists():
        return None
    if p.is_dir():
        return "dir"
    return hashlib.sha256(p.read_bytes()).hexdigest()


def message_problems(stderr, rc, case, cwd, input_blobs):
    """Reasons why a failed command's message is not clear; [] if it is."""
    probs = []
    lines = stderr.splitlines()
    if not lines:
        return ["nothing on standard error"]
    for l in lines:
        if len(l) > MAX_LINE:
            probs.append(f"a line of {len(l)} characters (limit {MAX_LINE})")
            break
    low = stderr
    for pat in INTERNAL:
        if pat in low:
            probs.append(f"library-internal text {pat!r}")
    m = re.search(r"\d{41,}", stderr)
    if m:
        probs.append(f"prints a number of {len(m.group())} digits")
    if rc >= 100:
        first = lines[0]
        if not first.strip():
            probs.append("CLI11 error with an empty first line")
    else:
        err = [l for l in lines if ERR_RE.match(l)]
        if len(err) != 1:
            probs.append(f"{len(err)} lines start with 'uvms: error:' (want exactly one)")
        stray = [l for l in lines if not ERR_RE.match(l) and not OTHER_LINE_RE.match(l)]
        if stray:
            probs.append(f"stray line on standard error: {stray[0][:80]!r}")
        if err:
            m = re.match(r"[^:]*: error: ([A-Z][A-Za-z]+): ", err[0])
            if m:
                probs.append(f"starts with a program component's name {m.group(1)!r}, not a file, key or option")
        # a run stopped at a non-finite state (exit 3) cannot name an input key: it must name the
        # partial files instead
        names = ["log.partial.csv"] if rc == 3 else case.names
        if err and names:
            if not any(n in err[0] for n in names):
                probs.append(f"the error names none of {names!r}")
    # echo of input files
    msg = stderr.encode("utf-8", "surrogateescape")[:2048]
    for p in sorted({str(cwd), str(cwd) + "/"} | set(case.files) | set(case.args), key=len, reverse=True):
        if len(p) > 8 and len(p) < 4096:
            msg = msg.replace(p.encode("utf-8", "surrogateescape"), b"<path>")
    for name, blob in input_blobs:
        w = MAX_ECHO + 1
        for i in range(0, max(0, len(msg) - w + 1)):
            if msg[i:i + w] in blob:
                j = i + w
                while j < len(msg) and msg[i:j + 1] in blob:
                    j += 1
                probs.append(f"echoes {j - i} bytes of {name}")
                break
    if rc == 2 and case.stdout_nonempty:
        probs.append("writes to standard output although it failed")
    return probs


def allowed_dirs(case, cwd):
    a = case.args
    out = []
    for opt in ("--out", "-o"):
        if opt in a:
            i = a.index(opt)
            if i + 1 < len(a) and a[i + 1]:
                out.append(Path(os.path.join(cwd, a[i + 1])))
            elif i + 1 < len(a) and a[0] == "run":  # an empty --out is taken as not given
                out.append(cwd / "runs")
    if a and a[0] == "run" and "--out" not in a:
        out.append(cwd / "runs")
    if a and a[0] == "plot" and "--out" not in a:
        out += [cwd / x for x in a[1:] if not x.startswith("-")]
    return out


def run_case(case, uvms, base, ctx, idx):
    root = base / f"{idx:04d}"
    cwd = root / "w" / "a" / "b"
    cwd.mkdir(parents=True)
    tmp = root / "tmp"
    tmp.mkdir()
    res = {"id": case.id, "family": case.family, "command": case.command(), "note": case.note}
    try:
        try:
            for rel, content in case.files.items():
                p = cwd / rel
                p.parent.mkdir(parents=True, exist_ok=True)
                if isinstance(content, str):
                    content = content.encode("utf-8", "surrogateescape")
                p.write_bytes(content)
            prior_hash = {}
            if case.prior:
                shutil.copytree(ctx["prior"], cwd / case.prior)
            if case.setup:
                case.setup(cwd, ctx)
            if case.prior:
                for n in ("log.csv", "summary.json"):
                    prior_hash[n] = digest(cwd / case.prior / n)
        except SkipCase as e:
            res.update(cls="skipped", reason=str(e), rc=None, stderr="", stdout="", seconds=0)
            return res
        allow = allowed_dirs(case, cwd) + [tmp]
        before = snapshot(root, allow)
        env = dict(os.environ, TMPDIR=str(tmp), LC_ALL="C.UTF-8")
        env.pop("UVMS_PLOT_DEBUG", None)
        t0 = time.monotonic()
        argv = [uvms] + [a for a in case.args]
        argv = [os.fsencode(a) if isinstance(a, str) else a for a in argv]
        p = subprocess.Popen(argv, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, env=env, start_new_session=True)
        hang = False
        try:
            if case.sig:
                try:
                    p.wait(timeout=case.sig_delay)
                except subprocess.TimeoutExpired:
                    p.send_signal(case.sig)
            out, err = p.communicate(timeout=case.timeout)
        except subprocess.TimeoutExpired:
            hang = True
            os.killpg(p.pid, signal.SIGKILL)
            out, err = p.communicate()
        secs = time.monotonic() - t0
        rc = p.returncode
        stdout = out.decode("utf-8", "replace")
        stderr = err.decode("utf-8", "surrogateescape")
        res.update(rc=rc, seconds=round(secs, 3), stdout=stdout[:1500], stderr=stderr[:3000])
        case.stdout_nonempty = bool(out.strip())

        def verdict(cls, reason=""):
            res.update(cls=cls, reason=reason)
            return res

        if hang:
            return verdict("hang", f"no answer within {case.timeout:g} s")
        for s in SANITIZER:
            if s in stderr:
                return verdict("crash", f"sanitizer report ({s})")
        want_sig = SIG_RC.get(case.sig) if case.sig else None
        if rc < 0 and not (case.sig and rc == -case.sig):
            return verdict("crash", f"killed by signal {-rc} ({signal.Signals(-rc).name})")
        if rc not in DOCUMENTED_RC and rc != want_sig and not (case.sig and rc == -case.sig):
            return verdict("crash", f"exit code {rc} is not documented")
        after = snapshot(root, allow)
        changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
        if changed:
            return verdict("silent", "wrote outside the output folder: " + ", ".join(changed[:5]))
        if case.prior and rc != 0:
            for n, h in prior_hash.items():
                if digest(cwd / case.prior / n) != h:
                    return verdict("lost", f"the failed/stopped run changed the previous run's {n}")
        if rc in (3, 130, 143) or (case.sig and rc == -case.sig):
            outs = allowed_dirs(case, cwd)
            try:
                for o in outs[:1]:
                    check_run_dir(o, partial=True)
            except Bad as e:
                return verdict("lost", f"stopped run: {e}")
        if case.sig:
            if rc == want_sig or rc == -case.sig:
                return verdict("valid", f"stopped cleanly by {case.sig.name} (exit {rc})")
            return verdict("lost" if rc == 0 else "unclear", f"exit {rc}, expected {want_sig} after {case.sig.name}")
        if rc == 0:
            if case.must_fail:
                return verdict("silent", "exit 0 on an input that must be refused")
            try:
                check_outputs(case, cwd, out)
            except Bad as e:
                return verdict("silent", str(e))
            return verdict("valid")
        blobs = []
        for rel in (case.inputs if case.inputs is not None else list(case.files)):
            q = Path(rel) if rel.startswith("/") else cwd / rel
            try:
                if q.is_file() and q.stat().st_size <= 8 << 20:
                    blobs.append((rel, q.read_bytes()))
            except OSError:
                pass
        if "/etc/passwd" in case.args or any("/etc/passwd" in a for a in case.args) or case.family == "plot":
            blobs.append(("/etc/passwd", Path("/etc/passwd").read_bytes()))
        probs = message_problems(stderr, rc, case, cwd, blobs)
        if probs:
            return verdict("unclear", "; ".join(probs))
        return verdict("clear")
    finally:
        if case.cleanup:
            try:
                case.cleanup(cwd)
            except Exception:
                pass


def check_outputs(case, cwd, stdout):
    a = case.args
    if not a:
        return
    cmd = a[0]
    if cmd == "run":
        outs = allowed_dirs(case, cwd)
        o = outs[0]
        if "--out" not in a or not a[a.index("--out") + 1]:  # runs/<name>: the one folder created
            subs = [x for x in o.iterdir()] if o.is_dir() else []
            if len(subs) != 1:
                raise Bad(f"expected one folder in runs/, found {len(subs)}")
            o = subs[0]
        check_run_dir(o)
    elif cmd == "export":
        if case.xml == "-":
            check_xml(stdout, "standard output", getattr(case, "xml_names", ()))
        elif case.xml:
            p = cwd / case.xml
            if p.is_symlink():
                raise Bad(f"{case.xml} is still a symbolic link: the export wrote through it")
            check_xml(p.read_bytes(), case.xml, getattr(case, "xml_names", ()))
    elif cmd == "dynamics":
        strict_json(stdout.decode("utf-8", "replace"), "dynamics output")
    elif cmd == "model":
        text = stdout.decode("utf-8", "replace")
        if "--json" in a:
            strict_json(text, "model check --json output")
        elif re.search(r"(?i)(?<![\w])-?(nan|inf|infinity)(?![\w])", text):
            raise Bad("model check printed a non-finite number: " +
                      re.search(r"(?i).{0,40}(?<![\w])-?(nan|inf|infinity)(?![\w]).{0,20}", text).group())
    elif cmd == "plot":
        outdir = cwd / a[a.index("--out") + 1] if "--out" in a else cwd / a[1]
        prefix = a[a.index("--prefix") + 1] if "--prefix" in a else ""
        fmt = a[a.index("--format") + 1] if "--format" in a else "png"
        for n in ("vehicle", "arms", "robot3d"):
            f = outdir / f"{prefix}{n}.{fmt}"
            if not f.is_file() or f.stat().st_size == 0:
                raise Bad(f"figure {f.name} missing or empty")
            if fmt == "png" and f.read_bytes()[:8] != b"\x89PNG\r\n\x1a\n":
                raise Bad(f"figure {f.name} is not a PNG")
        left = [x.name for x in outdir.iterdir() if x.name.endswith(".tmp")]
        if left:
            raise Bad(f"temporary figure files left behind: {left[:3]}")


# --------------------------------------------------------------------------------------------
# main


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--uvms", default=os.environ.get("UVMS", "uvms"), help="the tool (default: $UVMS or uvms)")
    ap.add_argument("--out", help="write a JSON report to this file")
    ap.add_argument("--jobs", type=int, default=2, help="cases run in parallel (default 2)")
    ap.add_argument("--list", action="store_true", help="list the cases and exit")
    ap.add_argument("--filter", help="run only cases whose id matches this regular expression")
    ap.add_argument("--keep", action="store_true", help="keep the temporary folder")
    ap.add_argument("--verbose", action="store_true", help="print every case's class and message")
    args = ap.parse_args()

    cases = build_cases()
    ids = [c.id for c in cases]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        sys.exit(f"corpus.py: duplicate case ids: {sorted(dup)}")
    if args.filter:
        cases = [c for c in cases if re.search(args.filter, c.id)]
    if args.list:
        for c in cases:
            print(f"{c.id:50s} {c.command()}")
        print(f"{len(cases)} cases")
        return 0

    uvms = shutil.which(args.uvms) or args.uvms
    if not os.access(uvms, os.X_OK):
        sys.exit(f"corpus.py: the tool {args.uvms!r} is not an executable file")
    uvms = os.path.abspath(uvms)

    t0 = time.monotonic()
    base = Path(tempfile.mkdtemp(prefix="uvms-corpus-"))
    results = []
    try:
        prior = base / "prior"
        r = subprocess.run([uvms, "run", "case1", "--quiet", "--out", str(prior), "--set", "duration=2"],
                           capture_output=True)
        if r.returncode != 0 or not (prior / "log.csv").is_file():
            sys.exit(f"corpus.py: the reference run failed (exit {r.returncode}): {r.stderr.decode()[:500]}")
        ctx = {"prior": prior}
        cases_dir = base / "cases"
        cases_dir.mkdir()
        # the signal cases first: they take a second each and should not wait behind others
        order = sorted(range(len(cases)), key=lambda i: (cases[i].sig is None, i))
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as ex:
            futs = {ex.submit(run_case, cases[i], uvms, cases_dir, ctx, i): i for i in order}
            for f in concurrent.futures.as_completed(futs):
                i = futs[f]
                try:
                    res = f.result()
                except Exception as e:  # a bug of the generator, not of the tool
                    res = {"id": cases[i].id, "family": cases[i].family, "command": cases[i].command(),
                           "cls": "crash", "reason": f"corpus.py itself failed on this case: {e!r}",
                           "rc": None, "stderr": "", "stdout": ""}
                res["command"] = cases[i].command(uvms)
                results.append((i, res))
                if args.verbose:
                    print(f"{res['cls']:8s} {res['id']}: rc={res.get('rc')} {res.get('reason', '')} "
                          f"| {res.get('stderr', '').strip()[:300]}", flush=True)
    finally:
        if args.keep:
            print(f"kept {base}")
        else:
            shutil.rmtree(base, ignore_errors=True)
    results = [r for _, r in sorted(results, key=lambda x: x[0])]
    wall = time.monotonic() - t0

    fams = sorted({r["family"] for r in results}, key=lambda f: [c.family for c in cases].index(f))
    table = {f: {c: 0 for c in CLASSES} for f in fams}
    for r in results:
        table[r["family"]][r["cls"]] += 1
    cols = [c for c in CLASSES if c != "skipped" or any(t["skipped"] for t in table.values())]
    print(f"{'family':10s}" + "".join(f"{c:>9s}" for c in cols) + f"{'total':>9s}")
    for f in fams:
        print(f"{f:10s}" + "".join(f"{table[f][c]:9d}" for c in cols) + f"{sum(table[f].values()):9d}")
    tot = {c: sum(table[f][c] for f in fams) for c in cols}
    print(f"{'total':10s}" + "".join(f"{tot[c]:9d}" for c in cols) + f"{len(results):9d}")
    print(f"{len(results)} cases in {wall:.1f} s with {args.jobs} job(s); tool {uvms}")

    bad = [r for r in results if r["cls"] not in GOOD]
    if bad:
        print(f"\n{len(bad)} case(s) neither clear nor valid:")
        for r in bad:
            print(f"\n[{r['cls']}] {r['id']}: {r.get('reason', '')}")
            print(f"  command: {r['command']}")
            if r.get("note"):
                print(f"  input: {r['note']}")
            print(f"  exit: {r.get('rc')}")
            for k in ("stderr", "stdout"):
                s = (r.get(k) or "").strip()
                if s:
                    s = s if len(s) <= 600 else s[:600] + f"... ({len(s)} chars shown of more)"
                    print(f"  {k}: " + s.replace("\n", "\n  " + " " * (len(k) + 2)))
    for r in results:
        if r["cls"] == "skipped":
            print(f"skipped {r['id']}: {r.get('reason')}")
    if args.out:
        Path(args.out).write_text(json.dumps({"tool": uvms, "seconds": round(wall, 1), "counts": tot,
                                              "by_family": table, "cases": results}, indent=1))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
