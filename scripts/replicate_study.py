#!/usr/bin/env python3
"""Replicates a study to N trials under a temporary folder, for the scaling measurements of
docs/performance.md (nothing here is committed data).

    /usr/bin/python3 scripts/replicate_study.py STUDY_YAML N OUT_DIR

Writes OUT_DIR/study.yaml and OUT_DIR/dogs/<dog>.yaml (the study's dogs, settings unchanged,
`trials:` pointing at OUT_DIR/trials/<dog>/*) and N trial folders, dealt round-robin over the
study's trials: the first copy of a trial keeps its name (so the Fig. 3 trials still match),
later copies are <trial>_r0001, ... Each copy is a folder of symbolic links to the original
files, so the inputs are the same bytes (read, hashed and parsed as usual) without N copies
on disk.
"""

import glob
import os
import sys

import yaml

study_path, n, out = os.path.abspath(sys.argv[1]), int(sys.argv[2]), os.path.abspath(sys.argv[3])
base = os.path.dirname(study_path)
study = yaml.safe_load(open(study_path))
os.makedirs(os.path.join(out, "dogs"), exist_ok=True)

trials = []  # (dog id, source folder)
dog_files = []
for entry in study["dogs"]:
    if isinstance(entry, str):
        dog_path = os.path.join(base, entry)
        dog = yaml.safe_load(open(dog_path))
        dog_dir = os.path.dirname(dog_path)
    else:  # inline dog: relative paths against the study file
        dog, dog_dir = dict(entry), base
    for t in sorted(glob.glob(os.path.join(dog_dir, dog["trials"]))):
        if os.path.isdir(t):
            trials.append((dog["id"], t))
    dog["trials"] = os.path.join(out, "trials", dog["id"], "*")
    name = os.path.join("dogs", dog["id"] + ".yaml")
    with open(os.path.join(out, name), "w") as f:
        yaml.safe_dump(dog, f, sort_keys=False)
    dog_files.append(name)

copies = {}
for i in range(n):
    dog_id, src = trials[i % len(trials)]
    k = copies.get(src, 0)
    copies[src] = k + 1
    name = os.path.basename(src) + ("" if k == 0 else "_r%04d" % k)
    d = os.path.join(out, "trials", dog_id, name)
    os.makedirs(d, exist_ok=True)
    for f in os.listdir(src):
        p = os.path.join(src, f)
        if os.path.isfile(p) and not os.path.exists(os.path.join(d, f)):
            os.symlink(p, os.path.join(d, f))

study["dogs"] = dog_files
with open(os.path.join(out, "study.yaml"), "w") as f:
    yaml.safe_dump(study, f, sort_keys=False)
print("replicate_study: %d trials (from %d) in %s" % (n, len(trials), out))
