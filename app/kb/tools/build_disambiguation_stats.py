"""One-off converter of the original importer's word-sense statistics into
``app/kb/data/disambiguator_stats.json``.

    .venv/bin/python -m app.kb.tools.build_disambiguation_stats [--xml PATH] [--seed PATH] [--check]

``disambiguator.xml`` (knowrob_addons comp_ehow ``etc/disambiguator.xml``, BSD) counts, for 97
instructions, how often each Cyc action occurred with each set of prepositions and how often
each object concept occurred with each action.  Cyc names become cogito concepts (the name
itself when the ontology has it, else ``cyc_name_conversion.yaml``), and every action gets the
WordNet 3.0 synsets the original linked to its Cyc name (``wn30_to_cyc.tsv``), so the importer's
disambiguator can look statistics up by synset.
"""
from __future__ import annotations

import argparse
import csv
import json
import sys
import xml.etree.ElementTree as ET
from collections import defaultdict
from pathlib import Path

import yaml

from app.kb.ontology import load_ontology

HERE = Path(__file__).resolve().parent
SHARED = Path(__file__).resolve().parents[4] / "shared/data/ontology"
DEFAULT_OUT = HERE.parent / "data" / "disambiguator_stats.json"


def build(xml_path: Path, seed_path: Path) -> dict:
    onto = load_ontology()
    conversion = yaml.safe_load((HERE / "cyc_name_conversion.yaml").read_text(encoding="utf-8"))
    synsets_of: dict[str, list[str]] = defaultdict(list)
    with open(seed_path, encoding="utf-8") as fh:
        for row in csv.DictReader(fh, delimiter="\t"):
            for cyc in row["cyc_concepts"].split("|"):
                synsets_of[cyc].append(row["wn30_synset"])

    def concept(cyc: str, kind: str) -> str | None:
        if cyc in conversion[kind]:
            return conversion[kind][cyc]
        if onto.has_class(cyc):
            return cyc
        raise SystemExit(f"{kind[:-1]} {cyc!r}: not in the ontology and not in cyc_name_conversion.yaml")

    root = ET.parse(xml_path).getroot()
    actions = []
    for node in root.findall("action"):
        cyc = node.get("name")
        evidence = [{"prepositions": sorted(p for p in (d.get("evidence") or "").split(";") if p),
                     "count": int(d.get("count"))} for d in node.findall("dependency")]
        actions.append({"cyc": cyc, "concept": concept(cyc, "actions"), "count": int(node.get("count")),
                        "synsets": sorted(synsets_of.get(cyc, [])), "evidence": evidence})
    objects = []
    for node in root.findall("object"):
        cyc = node.get("name")
        counts: dict[str, int] = defaultdict(int)
        for d in node.findall("dependency"):
            counts[d.get("evidence")] += int(d.get("count"))
        objects.append({"cyc": cyc, "concept": concept(cyc, "objects"),
                        "synsets": sorted(synsets_of.get(cyc, [])),
                        "actions": [{"cyc": a, "concept": concept(a, "actions"), "count": n}
                                    for a, n in sorted(counts.items())]})
    return {
        "source": "knowrob_addons comp_ehow etc/disambiguator.xml (BSD), converted by "
                  "app/kb/tools/build_disambiguation_stats.py",
        "instructions": int(root.find("instructions").get("count")),
        "objects_seen": int(root.find("objects").get("count")),
        "prepositions_seen": int(root.find("prepositions").get("count")),
        "preposition_totals": {p.get("name"): int(p.get("count")) for p in root.findall("preposition")},
        "actions": sorted(actions, key=lambda a: a["cyc"]),
        "objects": sorted(objects, key=lambda o: o["cyc"]),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--xml", type=Path, default=SHARED / "disambiguator.xml")
    parser.add_argument("--seed", type=Path, default=SHARED / "wn30_to_cyc.tsv")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args(argv)
    text = json.dumps(build(args.xml, args.seed), indent=1, sort_keys=True) + "\n"
    if args.check:
        same = args.out.is_file() and args.out.read_text(encoding="utf-8") == text
        print("up to date" if same else f"{args.out} differs from a rebuild")
        return 0 if same else 1
    args.out.write_text(text, encoding="utf-8")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
