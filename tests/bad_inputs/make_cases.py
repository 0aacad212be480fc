#!/usr/bin/env python3
"""Writes the bad-input corpus (tests/bad_inputs/README.md) into OUT_DIR.

    make_cases.py SOURCE_DIR OUT_DIR

Every case is a trial folder made from a bundled sample trial (or from a C3D file of
tests/data/c3d-org) with one fault, in each of the formats a trial folder may hold:
plain-text grf.csv/markers.csv/trial.yaml, C3D, Qualisys TSV and OpenSim TRC/MOT (the lab files
are written here from the sample trial, so a clean copy of each is also a good trial). The good
trials go into the same study, so one `quadwalk run` is the batch. OUT_DIR gets:

    study.yaml, dogs/dog3.yaml       the study (trials: ../trials/*)
    trials/<case>/                   one folder per case, good and bad
    cases.json                       case -> {"good": bool, "expect": [regex, ...], "why": text}
    dog_cases/<case>.yaml            bad dog files (ConfigError: exit 2 naming file, line, key)

Standard library only, deterministic (no randomness), so any python3 runs it.
"""

import json
import math
import os
import shutil
import struct
import sys

SRC = os.path.abspath(sys.argv[1])
OUT = os.path.abspath(sys.argv[2])
SAMPLE = os.path.join(SRC, "sample_trials", "dog3")
C3D_DIR = os.path.join(SRC, "tests", "data", "c3d-org")

cases = {}
dog_cases = {}


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def write(path, text, mode="w"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, mode) as f:
        f.write(text)


def trial_dir(name):
    d = os.path.join(OUT, "trials", name)
    os.makedirs(d, exist_ok=True)
    return d


def plain_case(name, base="trial_01", grf=None, markers=None, yaml=None, drop=(), good=False,
               expect=(), why=""):
    """A plain-text trial: the sample's three files, each optionally transformed."""
    d = trial_dir(name)
    for fname, fn in (("grf.csv", grf), ("markers.csv", markers), ("trial.yaml", yaml)):
        if fname in drop:
            continue
        text = read(os.path.join(SAMPLE, base, fname))
        write(os.path.join(d, fname), fn(text) if fn else text)
    cases[name] = {"good": good, "expect": list(expect), "why": why}


def lines(text):
    return text.rstrip("\n").split("\n")


def unlines(ls):
    return "\n".join(ls) + "\n"


def set_field(text, row, col, value):
    ls = lines(text)
    f = ls[row].split(",")
    f[col] = value
    ls[row] = ",".join(f)
    return unlines(ls)


def map_rows(text, fn, start=0, stop=None):
    ls = lines(text)
    stop = len(ls) if stop is None else stop
    for i in range(max(1, start), min(stop, len(ls))):
        ls[i] = ",".join(fn(i, ls[i].split(",")))
    return unlines(ls)


# ---- the sample trial as numbers, for the lab formats -------------------------------------
def table(text):
    ls = lines(text)
    head = ls[0].split(",")
    rows = [[float(v) if v.strip() else math.nan for v in l.split(",")] for l in ls[1:]]
    return head, rows


grf_head, grf_rows = table(read(os.path.join(SAMPLE, "trial_01", "grf.csv")))
mk_head, mk_rows = table(read(os.path.join(SAMPLE, "trial_01", "markers.csv")))
marker_names = [h[:-2] for h in mk_head[1::3]]
force_rate = round(1.0 / (grf_rows[1][0] - grf_rows[0][0]))
marker_rate = round(1.0 / (mk_rows[1][0] - mk_rows[0][0]), 6)


def num(fmt, v):
    return "" if math.isnan(v) else fmt % v


def qtm_3d(frames=None, freq=None, rows=None):
    rows = mk_rows if rows is None else rows
    out = [
        "NO_OF_FRAMES\t%s" % (len(rows) if frames is None else frames),
        "NO_OF_CAMERAS\t8",
        "NO_OF_MARKERS\t%d" % len(marker_names),
        "FREQUENCY\t%s" % (("%g" % marker_rate) if freq is None else freq),
        "NO_OF_ANALOG\t0",
        "ANALOG_FREQUENCY\t0",
        "DESCRIPTION\t--",
        "TIME_STAMP\t2024-01-01, 10:00:00\t0.0",
        "DATA_INCLUDED\t3D",
        "MARKER_NAMES\t" + "\t".join(marker_names),
        "\t".join(["Frame", "Time"] + ["%s %s" % (m, a) for m in marker_names for a in "XYZ"]),
    ]
    for i, r in enumerate(rows):
        vals = []
        for k in range(len(marker_names)):
            xyz = r[1 + 3 * k:4 + 3 * k]
            # QTM writes a gap as the triple (0, 0, 0).
            vals += ["0.000"] * 3 if any(math.isnan(v) for v in xyz) else [
                "%.3f" % (v * 1000) for v in xyz]
        out.append("\t".join([str(i + 1), "%.5f" % r[0]] + vals))
    return unlines(out)


def qtm_force(freq=None, rows=None, corners=None):
    rows = grf_rows if rows is None else rows
    c = corners or [(600, 400, 0), (-600, 400, 0), (-600, -400, 0), (600, -400, 0)]
    out = [
        "NO_OF_SAMPLES\t%d" % len(rows),
        "FREQUENCY\t%s" % (str(force_rate) if freq is None else freq),
        "TIME_STAMP\t2024-01-01, 10:00:00\t0.0",
        "FIRST_SAMPLE\t1",
        "DESCRIPTION\tForce data in world coordinates",
        "DATA_INCLUDED\tForce",
        "FORCE_PLATE_TYPE\tAmti",
        "FORCE_PLATE_MODEL\tUnknown",
        "FORCE_PLATE_NAME\tForce-plate 1",
    ]
    for (name, (x, y, z)) in zip(("POSX_POSY", "NEGX_POSY", "NEGX_NEGY", "POSX_NEGY"), c):
        out += ["FORCE_PLATE_CORNER_%s_X\t%f" % (name, x), "FORCE_PLATE_CORNER_%s_Y\t%f" % (name, y),
                "FORCE_PLATE_CORNER_%s_Z\t%f" % (name, z)]
    out += ["FORCE_PLATE_LENGTH\t1200.0", "FORCE_PLATE_WIDTH\t800.0",
            "Sample\tTime\tForce_X\tForce_Y\tForce_Z\tMoment_X\tMoment_Y\tMoment_Z\tCOP_X\tCOP_Y\tCOP_Z"]
    for i, r in enumerate(rows):
        # QTM writes the force on the plate: the opposite of the force on the animal.
        out.append("\t".join([str(i + 1), "%.5f" % r[0]] + ["%.6f" % -v for v in r[1:4]] +
                             ["0.000000"] * 6))
    return unlines(out)


def trc(rate=None, units="mm", rows=None, scale=1000.0):
    rows = mk_rows if rows is None else rows
    rate = ("%.2f" % marker_rate) if rate is None else rate
    out = [
        "PathFileType\t4\t(X/Y/Z)\tmarkers.trc",
        "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames",
        "%s\t%s\t%d\t%d\t%s\t%s\t1\t%d" % (rate, rate, len(rows), len(marker_names), units, rate,
                                          len(rows)),
        "\t".join(["Frame#", "Time"] + [m + "\t\t" for m in marker_names]).rstrip("\t"),
        "\t".join(["", ""] + ["X%d\tY%d\tZ%d" % (k + 1, k + 1, k + 1) for k in range(len(marker_names))]),
        "",
    ]
    for i, r in enumerate(rows):
        v = []
        for k in range(len(marker_names)):
            x, y, z = r[1 + 3 * k:4 + 3 * k]
            v += [x * scale, z * scale, -y * scale]  # OpenSim ground: x forward, y up
        out.append("\t".join([str(i + 1), "%.6f" % r[0]] + [num("%.6f", a) for a in v]))
    return unlines(out)


def mot(rows=None, bad=None):
    rows = grf_rows if rows is None else rows
    out = ["grf.mot", "version=1", "nRows=%d" % len(rows), "nColumns=7", "inDegrees=yes",
           "endheader",
           "time\tground_force_vx\tground_force_vy\tground_force_vz\tground_force_px\t"
           "ground_force_py\tground_force_pz"]
    for i, r in enumerate(rows):
        t, fx, fy, fz = r[:4]
        vals = ["%.4f" % t, "%.6f" % fx, "%.6f" % fz, "%.6f" % -fy, "0", "0", "0"]
        if bad and i == bad[0]:
            vals[bad[1]] = bad[2]
        out.append("\t".join(vals))
    return unlines(out)


def lab_case(name, files, good=False, expect=(), why=""):
    d = trial_dir(name)
    for fname, content in files.items():
        write(os.path.join(d, fname), content, "wb" if isinstance(content, bytes) else "w")
    shutil.copy(os.path.join(SAMPLE, "trial_01", "trial.yaml"), os.path.join(d, "trial.yaml"))
    cases[name] = {"good": good, "expect": list(expect), "why": why}


# ---- good trials ----------------------------------------------------------------------------
for t in sorted(os.listdir(SAMPLE)):
    plain_case("good_plain_" + t, base=t, good=True, why="the bundled sample trial, unchanged")
lab_case("good_qtm", {"walk.tsv": qtm_3d(), "walk_f_1.tsv": qtm_force()}, good=True,
         why="the sample trial as a Qualisys 3D + force export")
lab_case("good_opensim", {"walk.trc": trc(), "walk.mot": mot()}, good=True,
         why="the sample trial as an OpenSim TRC + MOT pair")

# ---- plain text ------------------------------------------------------------------------------
F = lambda s: "%.3f" % s  # noqa: E731
plain_case("grf_truncated", grf=lambda t: t[: len(t) // 2].rsplit(",", 1)[0],
           expect=[r"grf\.csv:\d+", r"(?i)field|column|expected|missing|truncat"],
           why="grf.csv cut mid-row (a copy interrupted)")
plain_case("grf_wrong_type", grf=lambda t: set_field(t, 42, 3, "heavy"),
           expect=[r"grf\.csv:43:", r"Fz", r"heavy"], why="a word where Fz's number should be")
plain_case("grf_nan_storm", grf=lambda t: map_rows(t, lambda i, f: f[:1] + ["nan"] * 3, 200, 1500),
           expect=[r"(?i)grf|force|Fz|nan|missing|gap"], why="1300 ms of the force record NaN")
plain_case("grf_absurd_rate",
           grf=lambda t: map_rows(t, lambda i, f: ["%.9f" % ((i - 1) * 1e-7)] + f[1:]),
           expect=[r"grf\.csv:3:1: field 'time'", r"1e\+07 Hz", r"not plausible", r"seconds"],
           why="time step 0.1 us: a 10 MHz force plate")
plain_case("grf_time_backwards", grf=lambda t: set_field(t, 500, 0, "0.100"),
           expect=[r"grf\.csv:501", r"(?i)time"], why="one time stamp out of order")
plain_case("grf_missing_column",
           grf=lambda t: unlines([",".join(l.split(",")[:3]) for l in lines(t)]),
           expect=[r"grf\.csv", r"Fz"], why="no Fz column")
plain_case("grf_header_only", grf=lambda t: lines(t)[0] + "\n",
           expect=[r"grf\.csv", r"(?i)no data|rows|empty|samples"], why="a header and no data")
plain_case("grf_missing_plate", drop=("grf.csv",),
           expect=[r"grf\.csv", r"(?i)not found"], why="no force-plate file at all")
plain_case("grf_binary_garbage", grf=lambda t: "time,Fx,Fy,Fz\n" + "\x01\x02\xff\xfe" * 64 + "\n",
           expect=[r"grf\.csv:2"], why="bytes that are not text")
plain_case("grf_huge_values", grf=lambda t: map_rows(t, lambda i, f: f[:3] + ["1e300"], 1, None),
           expect=[r"^failed: com: plate-derived mass .*e\+\d+ kg differs"],
           why="Fz = 1e300 N throughout")
plain_case("mass_mismatch_double",
           grf=lambda t: map_rows(t, lambda i, f: f[:3] + [F(2.0 * float(f[3]))]),
           expect=[r"(?i)mass"], why="the plate weighs the dog at twice the dog file's mass")
plain_case("steps_not_covered",
           grf=lambda t: unlines(lines(t)[:301]),
           expect=[r"(?i)step|force record|cover"],
           why="the force record stops at 0.3 s, before the analysed step")
plain_case("markers_truncated", markers=lambda t: t[: int(len(t) * 0.6)].rsplit(",", 3)[0],
           expect=[r"markers\.csv:\d+"], why="markers.csv cut mid-row")
plain_case("markers_wrong_type", markers=lambda t: set_field(t, 100, 4, "left"),
           expect=[r"markers\.csv:101:", r"LH_x", r"left"], why="a word in LH_x")
plain_case("markers_nan_storm",
           markers=lambda t: map_rows(t, lambda i, f: f[:4] + ["nan"] * 12, 1, None),
           expect=[r"(?i)LH|RH|LF|RF|foot|contact|missing"], why="every foot marker NaN")
plain_case("markers_missing_marker",
           markers=lambda t: unlines([",".join(l.split(",")[:13]) for l in lines(t)]),
           expect=[r"markers\.csv", r"RF"], why="no RF marker columns")
plain_case("markers_wrong_units",
           markers=lambda t: map_rows(t, lambda i, f: f[:1] + [("%.2f" % (1000 * float(v))) if v.strip() else "" for v in f[1:]]),
           expect=[r"markers\.csv:\d+:\d+: field '\w+_[xyz]'", r"not plausible", r"millimetres"],
           why="marker positions in mm, not m")
plain_case("markers_absurd_rate",
           markers=lambda t: map_rows(t, lambda i, f: ["%.6f" % ((i - 1) * 10.0)] + f[1:]),
           expect=[r"markers\.csv:3:1: field 'time'", r"0\.1 Hz", r"not plausible"],
           why="one marker frame every 10 s (0.1 Hz)")
plain_case("trial_yaml_broken", yaml=lambda t: t + "notes: [unclosed\n",
           expect=[r"trial\.yaml:\d+", r"(?i)yaml"], why="trial.yaml not valid YAML")
plain_case("trial_yaml_wrong_type", yaml=lambda t: t.replace("dog: dog3", "dog: [dog3, dog4]"),
           expect=[r"trial\.yaml:\d+", r"dog"], why="dog: a list, not a name")

# ---- C3D (tests/data/c3d-org) ------------------------------------------------------------------
c3d = open(os.path.join(C3D_DIR, "TYPE-2.C3D"), "rb").read()
lab_case("c3d_truncated", {"walk.c3d": c3d[:3000]},
         expect=[r"walk\.c3d", r"(?i)truncat|ends|short|bytes"], why="a C3D file cut at 3000 bytes")


def c3d_with(offset, fmt, value):
    b = bytearray(c3d)
    struct.pack_into(fmt, b, offset, value)
    return bytes(b)


# Header words (16-bit, 1-based): 2 = points, 3 = analog samples per frame, 5 = last frame.
lab_case("c3d_huge_declared_frames", {"walk.c3d": c3d_with(8, "<H", 65535)},
         expect=[r"walk\.c3d", r"(?i)frame|data|bytes|truncat|exceed|beyond"],
         why="header says 65535 frames, the file holds far fewer")
lab_case("c3d_huge_declared_points", {"walk.c3d": c3d_with(2, "<H", 32767)},
         expect=[r"walk\.c3d", r"(?i)point|used|header|data|bytes|truncat"],
         why="header says 32767 points")
lab_case("c3d_bad_parameter_block", {"walk.c3d": c3d_with(0, "<B", 200)},
         expect=[r"walk\.c3d", r"(?i)param|block|c3d|format"],
         why="the parameter-section pointer points past the file")
lab_case("c3d_not_c3d", {"walk.c3d": b"GIF89a" + bytes(range(256)) * 8},
         expect=[r"walk\.c3d", r"(?i)c3d|not|format|recogn"], why="an image renamed .c3d")

# ---- Qualisys TSV --------------------------------------------------------------------------------
q3 = qtm_3d()
lab_case("qtm_truncated", {"walk.tsv": q3[: int(len(q3) * 0.7)].rsplit("\t", 2)[0],
                           "walk_f_1.tsv": qtm_force()},
         expect=[r"walk\.tsv:\d+"], why="the 3D export cut mid-row")
lab_case("qtm_wrong_type", {"walk.tsv": qtm_3d(freq="fast"), "walk_f_1.tsv": qtm_force()},
         expect=[r"walk\.tsv:\d+:2: field 'FREQUENCY'", r"fast"], why="FREQUENCY fast")
lab_case("qtm_huge_declared_frames", {"walk.tsv": qtm_3d(frames=2000000000),
                                      "walk_f_1.tsv": qtm_force()},
         expect=[r"walk\.tsv", r"NO_OF_FRAMES|frames|rows"], why="NO_OF_FRAMES 2e9, 408 rows")
lab_case("qtm_absurd_rate", {"walk.tsv": qtm_3d(), "walk_f_1.tsv": qtm_force(freq="0.001")},
         expect=[r"walk_f_1\.tsv:2:2: field 'FREQUENCY'", r"0\.001 Hz", r"not plausible"],
         why="the force export's FREQUENCY is 0.001 Hz")
lab_case("qtm_missing_plate", {"walk.tsv": qtm_3d()},
         expect=[r"walk\.tsv", r"(?i)force export"], why="a 3D export with no force export")
lab_case("qtm_degenerate_plate", {"walk.tsv": qtm_3d(),
                                  "walk_f_1.tsv": qtm_force(corners=[(0, 0, 0)] * 4)},
         expect=[r"walk_f_1\.tsv", r"(?i)corner"], why="all four plate corners at one point")

# ---- OpenSim TRC / MOT ----------------------------------------------------------------------------
lab_case("trc_wrong_units", {"walk.trc": trc(units="furlongs"), "walk.mot": mot()},
         expect=[r"walk\.trc", r"furlongs"], why="Units furlongs")
lab_case("trc_absurd_rate", {"walk.trc": trc(rate="-60"), "walk.mot": mot()},
         expect=[r"walk\.trc", r"(?i)rate"], why="DataRate -60")
tr = trc()
lab_case("trc_truncated", {"walk.trc": tr[: int(len(tr) * 0.5)].rsplit("\t", 5)[0],
                           "walk.mot": mot()},
         expect=[r"walk\.trc"], why="the TRC cut mid-row")
lab_case("mot_wrong_type", {"walk.trc": trc(), "walk.mot": mot(bad=(300, 3, "up"))},
         expect=[r"walk\.mot:\d+", r"up"], why="a word in ground_force_vz")
lab_case("mot_missing_plate", {"walk.trc": trc()},
         expect=[r"(?i)\.mot|force|mot"], why="markers with no MOT file")

# ---- dog files (a ConfigError stops the run: exit 2 naming the file, line and key) ----------------
dog = read(os.path.join(SRC, "config", "dogs", "dog3.yaml"))
dog = dog.replace("trials: ../../sample_trials/dog3/*", "trials: ../trials/*")
write(os.path.join(OUT, "dogs", "dog3.yaml"), dog)
write(os.path.join(OUT, "dogs", "dog3_good.yaml"), dog.replace("../trials/*", "../trials/good_*"))
write(os.path.join(OUT, "study_good.yaml"),
      "study: bad-inputs\ndogs: [dogs/dog3_good.yaml]\ndefaults:\n  filter: {cutoff_hz: 25}\n"
      "  mass_bias_p: 0.6\nfig3_trials: []\n")
write(os.path.join(OUT, "study.yaml"),
      "study: bad-inputs\ndogs: [dogs/dog3.yaml]\ndefaults:\n  filter: {cutoff_hz: 25}\n"
      "  mass_bias_p: 0.6\nfig3_trials: []\n")


def dog_case(name, text, expect, why):
    write(os.path.join(OUT, "dog_cases", name + ".yaml"), text)
    dog_cases[name] = {"expect": expect, "why": why}


trials_glob = "trials: " + os.path.join(OUT, "trials", "good_plain_*")
gdog = dog.replace("trials: ../trials/*", trials_glob)
dog_case("dog_mass_text", gdog.replace("mass_kg: 21.7", "mass_kg: heavy"),
         [r"dog_mass_text\.yaml", r":5", r"mass_kg"], "mass_kg: heavy")
dog_case("dog_mass_negative", gdog.replace("mass_kg: 21.7", "mass_kg: -21.7"),
         [r"dog_mass_negative\.yaml", r":5", r"mass_kg"], "a negative mass")
dog_case("dog_unknown_key", gdog.replace("breed:", "bread:"),
         [r"dog_unknown_key\.yaml", r"bread"], "a misspelt key")
dog_case("dog_not_yaml", gdog + "markers: {trunk: [\n",
         [r"dog_not_yaml\.yaml", r"(?i)yaml"], "not valid YAML")
dog_case("dog_absurd_cutoff", gdog + "filter: {cutoff_hz: 1e9}\n",
         [r"dog_absurd_cutoff\.yaml", r"cutoff"], "a 1 GHz filter cutoff")

write(os.path.join(OUT, "cases.json"),
      json.dumps({"trials": cases, "dogs": dog_cases}, indent=1, sort_keys=True) + "\n")
print("make_cases: %d trial cases (%d good), %d dog-file cases in %s" %
      (len(cases), sum(c["good"] for c in cases.values()), len(dog_cases), OUT))
