#!/usr/bin/python3
"""findings.json (written by `mindgraph report` beside index.html) as a Markdown page.

Usage:
  findings_markdown.py FINDINGS_JSON [--out FILE]     (default: standard output)

docs/reproduction.md is this page for the five-seed, full-protocol runs of ./reproduce.sh:
  ./reproduce.sh
  /usr/bin/python3 cli/report/findings_markdown.py results/paper/report/findings.json \
      --out docs/reproduction.md

Exit status: 0 success, 2 a missing or malformed findings.json (the message names it),
5 the output cannot be written.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from mgreport.findings_md import markdown  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(prog="findings_markdown.py",
                                 description="findings.json as a Markdown page")
    ap.add_argument("findings_json")
    ap.add_argument("--out", default="-", help="output file (default: standard output)")
    a = ap.parse_args(argv)
    try:
        with open(a.findings_json, encoding="utf-8") as f:
            doc = json.load(f)
        text = markdown(doc, a.findings_json)
    except OSError as e:
        sys.stderr.write(f"findings_markdown.py: error: {a.findings_json}: cannot read "
                         f"({e.strerror or e})\n")
        return 2
    except (json.JSONDecodeError, ValueError, KeyError, TypeError) as e:
        what = f"missing key {e}" if isinstance(e, KeyError) else str(e)
        sys.stderr.write(f"findings_markdown.py: error: {a.findings_json}: malformed "
                         f"findings ({what})\n")
        return 2
    if a.out == "-":
        sys.stdout.write(text)
        return 0
    try:
        tmp = a.out + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, a.out)
    except OSError as e:
        sys.stderr.write(f"findings_markdown.py: error: {a.out}: cannot write "
                         f"({e.strerror or e})\n")
        return 5
    return 0


if __name__ == "__main__":
    sys.exit(main())
