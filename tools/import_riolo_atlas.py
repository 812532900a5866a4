#!/usr/bin/env python3
"""Converts the Riolo craniofacial growth atlas (../shared/data/growth-riolo: the CSV exports of the R
package "Riolo" 0.1.0 by Kevin Middleton, MIT licence) into assets/growth/riolo.json
("format": "likeness-growth-atlas/1").

Every mean, SD and N is copied as printed (no re-rounding); rows without a mean are template rows of the
source and are skipped. Landmark codes (CO, PG, ...) get the stable lower-case names the growth landmark
files use; bilateral points (condylion, gonion, articulare) match the names <point>-l and <point>-r.

Usage: tools/import_riolo_atlas.py [ATLAS_DIR] [OUT_FILE]
"""
import csv
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "shared", "data", "growth-riolo")
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "assets", "growth", "riolo.json")

# Atlas code -> (name, bilateral, description).
LANDMARKS = {
    "S": ("sella", False, "Centre of the sella turcica (pituitary fossa) of the sphenoid."),
    "N": ("nasion", False, "Midpoint of the frontonasal suture."),
    "BA": ("basion", False, "Anterior margin of the foramen magnum on the midline."),
    "ANS": ("anterior-nasal-spine", False, "Tip of the anterior nasal spine of the maxilla."),
    "PNS": ("posterior-nasal-spine", False, "Tip of the posterior spine of the palatine bone (back of the hard palate)."),
    "A": ("point-a", False, "Deepest midline point of the maxillary alveolar concavity (subspinale)."),
    "B": ("point-b", False, "Deepest midline point of the mandibular alveolar concavity (supramentale)."),
    "PG": ("pogonion", False, "Most anterior point of the bony chin on the midline."),
    "GN": ("gnathion", False, "Midline point of the chin between pogonion and menton."),
    "ME": ("menton", False, "Lowest point of the mandibular symphysis on the midline."),
    "CO": ("condylion", True, "Most superior-posterior point of the mandibular condyle."),
    "GO": ("gonion", True, "Most inferior, posterior and outward point of the angle of the mandible."),
    "AR": ("articulare", True, "Where the posterior border of the ramus crosses the basal outline of the cranium."),
}


def read(path):
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if r["Mean"].strip():
                rows.append(r)
    return rows


def number(text):
    value = float(text)
    return int(value) if value.is_integer() else value


def variables(rows, kind):
    out = {}
    for r in rows:
        code = r["Short_Name"]
        v = out.setdefault(code, {"code": code, "name": r["Long_Name"], "source_id": int(r["Variable_Num"]),
                                  "landmarks": [], "male": {"age": [], "mean": [], "sd": [], "n": []},
                                  "female": {"age": [], "mean": [], "sd": [], "n": []}})
        series = v[r["Sex"].lower()]
        series["age"].append(number(r["Age"]))
        series["mean"].append(number(r["Mean"]))
        series["sd"].append(number(r["SD"]))
        series["n"].append(int(r["N"]))
    for v in out.values():
        parts = {"ANS-N-S": ["ANS", "N", "S"], "A-N-S": ["A", "N", "S"], "B-N-S": ["B", "N", "S"]}.get(
            v["code"], v["code"].split("-"))
        if kind == "angular":
            # S-N-A is the angle at N between sella and the third point.
            parts = ["S", "N", parts[0]]
        for p in parts:
            if p not in LANDMARKS:
                sys.exit(f"unknown landmark code {p} in {v['code']}")
        v["landmarks"] = parts
        for sex in ("male", "female"):
            ages = v[sex]["age"]
            if ages != sorted(ages) or len(set(ages)) != len(ages):
                sys.exit(f"{v['code']} {sex}: ages not ascending")
    return sorted(out.values(), key=lambda v: v["source_id"])


def main():
    linear = variables(read(os.path.join(SRC, "Riolo_data_ods_Linear.csv")), "linear")
    angular = variables(read(os.path.join(SRC, "Riolo_data_ods_Angular.csv")), "angular")
    doc = {
        "format": "likeness-growth-atlas/1",
        "id": "riolo",
        "title": "An Atlas of Craniofacial Growth: cephalometric standards from the University School Growth Study",
        "citation": "Riolo ML, Moyers RE, McNamara JA, Hunter WS (1974). An atlas of craniofacial growth: "
                    "cephalometric standards from the University School Growth Study, the University of Michigan. "
                    "Craniofacial Growth Series, Monograph 2. Center for Human Growth and Development, Ann Arbor.",
        "transcription": "R package Riolo 0.1.0 (Kevin Middleton, github.com/kmiddleton/Riolo_CF_Growth_Data, "
                         "inst/extdata/Riolo_data.ods at commit b48a606, with the 2021 fix of the male age-16 ANS-N "
                         "mean); MIT licence, Copyright (c) 2020 Kevin Middleton. The figures are the atlas's.",
        "units": {"linear": "mm on lateral cephalograms (8.7 % enlargement: multiply by 0.871 for true size)",
                  "angular": "degrees", "age": "years"},
        "landmarks": [{"code": c, "name": n, "bilateral": b, "description": d} for c, (n, b, d) in LANDMARKS.items()],
        "linear": linear,
        "angular": angular,
    }
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    print(f"wrote {OUT}: {len(linear)} distances, {len(angular)} angles")


main()
