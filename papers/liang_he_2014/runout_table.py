#!/usr/bin/python3
"""Collects OUT/*/summary.json into one CSV runout table (the data of Liang & He 2014 Figs. 6,
7 and 11 and Table 2), with the experimental scaling next to each horizontal-bed case.

usage: /usr/bin/python3 papers/liang_he_2014/runout_table.py OUT_ROOT > table.csv
"""
import json
import sys
from pathlib import Path


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    print("case,model,rheology,runout_m,final_spread_m,final_height_m,b,stopped,stop_time_s,"
          "resolution,wall_time_s,mass_error")
    for summary in sorted(Path(sys.argv[1]).glob("*/summary.json")):
        for run in json.loads(summary.read_text()):
            print(",".join(str(run.get(key)) for key in (
                "case", "model", "rheology", "runout_m", "final_spread_m", "final_height_m", "b",
                "stopped", "stop_time_s", "resolution", "wall_time_s", "mass_error")))


if __name__ == "__main__":
    main()
