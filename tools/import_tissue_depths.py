#!/usr/bin/env python3
"""Converts the tissue-depth transcriptions of ../shared/reference/tissue-depths (seed 001,
Appendices B-D) into the project's depth CSVs in assets/tissue-depth/.

Every reference column and value is copied as printed (no re-rounding). Added columns:
  set, population_id, group   -- with sex they form the table id  set:population_id:sex:group
  landmark                    -- the stable row key the landmark catalogues map to
  missing_reason              -- why an empty cell is empty (from damaged_cells.csv)
  note                        -- repairs, doubts and failed checks on values that are present
Helmer's unreadable age labels (unlabelled_2..5) get the inferred decades 30-39, 40-49, 50-59
and 60+ in `group` (NOTES.md 4.5); `age_group` keeps the label as transcribed.

Usage: tools/import_tissue_depths.py [REFERENCE_DIR] [OUT_DIR]
"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REF = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "shared", "reference", "tissue-depths")
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "assets", "tissue-depth")

RHINE = ["supraglabella", "glabella", "nasion", "end-of-nasals", "mid-philtrum", "upper-lip-margin",
         "lower-lip-margin", "chin-lip-fold", "mental-eminence", "beneath-chin", "frontal-eminence",
         "supraorbital", "suborbital", "inferior-malar", "lateral-orbit", "zygomatic-arch", None,
         "supraglenoid", "gonion", "supra-m2", "occlusal-line", "sub-m2"]
MANHEIN = ["glabella", "nasion", "end-of-nasals", "lateral-nostril", "mid-philtrum", "chin-lip-fold",
           "mental-eminence", "beneath-chin", "supraorbital", "suborbital", "supracanine", "subcanine",
           "posterior-maxilla", "superior-mid-mandible", "inferior-mid-mandible", "lateral-eye-orbit",
           "anterior-zygoma", "gonion", "root-of-zygoma"]
HELMER = ["vertex", "trichion", "metopion", "ophryon", "glabella", "nasion", "nasal-bone", "end-of-nasal",
          "lateral-nasal", "alare", "subnasale", "upper-lip", "lower-lip", "labiomental", "pogonion",
          "gnathion", "lateral-forehead", "medial-supraorbital", "orbitale", "canine-fossa",
          "upper-first-molar", "lower-first-molar", "mandibular", "frontotemporale", "lateral-orbit",
          "lateral-zygomatic", "zygomaxillare", "midmandible", "euryon", "temporalis", "zygomatic-arch",
          "midmasseter", "gonion", "opisthocranion"]
HELMER_GROUPS = {"20-29": "20-29", "unlabelled_2": "30-39", "unlabelled_3": "40-49",
                 "unlabelled_4": "50-59", "unlabelled_5": "60+"}

TABLES = [  # reference file, table, set, population_id, keys, output file
    ("B1_rhine_american_caucasian.csv", "B1", "rhine", "american-caucasian", RHINE, "b1_rhine_american_caucasian.csv"),
    ("B2_rhine_american_black.csv", "B2", "rhine", "american-black", RHINE, "b2_rhine_american_black.csv"),
    ("C1_manhein2000_black_normal_weight.csv", "C1", "manhein", "black", MANHEIN, "c1_manhein_black.csv"),
    ("C2_manhein2000_white_normal_weight.csv", "C2", "manhein", "white", MANHEIN, "c2_manhein_white.csv"),
    ("D1_helmer1984_white_european_groups1-3.csv", "D1", "helmer", "white-european", HELMER, "d1_helmer_white_european.csv"),
    ("D2_helmer1984_white_european_groups4-5.csv", "D2", "helmer", "white-european", HELMER, "d2_helmer_white_european.csv"),
]
REFERENCE_COLUMNS = ["source", "population", "sex", "build", "age_group", "landmark_no", "landmark_name",
                     "mean_mm", "sd_mm", "min_mm", "max_mm", "n"]
ADDED_COLUMNS = ["set", "population_id", "group", "landmark", "missing_reason", "note"]


def read(name):
    with open(os.path.join(REF, name), newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def group_of(table, code):
    """damaged_cells group code (F19-34, M-g2, all) -> (sex, age_group as in the main CSVs) or None."""
    if code == "all":
        return None
    sex = {"F": "female", "M": "male"}[code[0]]
    age = code[1:]
    if age.startswith("-g"):
        k = int(age[2:])
        age = "20-29" if k == 1 else "unlabelled_%d" % k
    return sex, age


def landmark_numbers(text):
    if "-" in text:
        lo, hi = text.split("-")
        return range(int(lo), int(hi) + 1)
    return [int(text)]


def main():
    damaged = read("damaged_cells.csv")
    checks = read("sanity_checks.csv")
    os.makedirs(OUT, exist_ok=True)
    for ref_file, table, set_key, population_id, keys, out_file in TABLES:
        missing, notes = {}, {}
        for d in damaged:
            if d["table"] != table or d["field"] in ("landmark_name", "landmark_no"):
                continue
            g = group_of(table, d["group"])
            assert g is not None, d
            extra = ['printed "%s"' % d["raw_ocr"]] if d["raw_ocr"] else []
            if d["candidate"]:
                extra.append("candidate %s (%s confidence), not used" % (d["candidate"], d["candidate_confidence"]))
            text = "%s: %s%s" % (d["field"], d["reason"], " [" + "; ".join(extra) + "]" if extra else "")
            status = d["status"]
            for no in landmark_numbers(d["landmark_no"]):
                key = (g[0], g[1], no)
                if status in ("left empty", "partly kept"):
                    missing.setdefault(key, []).append(text)
                elif status in ("repaired", "kept as printed (doubt)"):
                    notes.setdefault(key, []).append("%s %s" % (d["field"], status) + text[len(d["field"]):])
                else:
                    raise SystemExit("unknown status " + status)
        for c in checks:
            if c["table"] == table:
                key = (c["sex"], c["age_group"], int(c["landmark_no"]))
                notes.setdefault(key, []).append("check %s (%s): %s" % (c["check"], c["severity"], c["detail"]))
        rows = read(ref_file)
        with open(os.path.join(OUT, out_file), "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(REFERENCE_COLUMNS + ADDED_COLUMNS)
            for r in rows:
                no = int(r["landmark_no"])
                key = (r["sex"], r["age_group"], no)
                group = r["build"] if set_key == "rhine" else HELMER_GROUPS.get(r["age_group"], r["age_group"])
                reason = " | ".join(missing.pop(key, []))
                if not r["mean_mm"]:
                    assert reason, "empty mean without a reason: %s %s" % (table, key)
                w.writerow([r[c] for c in REFERENCE_COLUMNS] +
                           [set_key, population_id, group, keys[no - 1], reason, " | ".join(notes.pop(key, []))])
        assert not missing, "damaged cells without a row: %s %s" % (table, list(missing))
        assert not notes, "notes without a row: %s %s" % (table, list(notes))
        print("%s: %d rows -> %s" % (ref_file, len(rows), out_file))


if __name__ == "__main__":
    main()
