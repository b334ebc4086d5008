#!/usr/bin/env python3
"""Counts test cases in catkin's result XML files, prints each failure readably, and ends with 'N passed, N failed'.

Exit status: 0 if at least one test ran and none failed, 1 otherwise. A result file that is missing its test cases
(a test binary that crashed or timed out) counts as a failure.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def main(results_dir):
    passed, failed, skipped = 0, 0, 0
    failures = []
    files = sorted(glob.glob(os.path.join(results_dir, "**", "*.xml"), recursive=True))
    for path in files:
        name = os.path.relpath(path, results_dir)
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as e:
            failed += 1
            failures.append((name, "unreadable result file", str(e)))
            continue
        cases = root.iter("testcase")
        seen = 0
        for case in cases:
            seen += 1
            label = "%s.%s" % (case.get("classname", ""), case.get("name", ""))
            bad = case.find("failure")
            if bad is None:
                bad = case.find("error")
            if bad is not None:
                failed += 1
                text = (bad.get("message") or "") + "\n" + (bad.text or "")
                failures.append((name, label, text.strip()))
            elif case.find("skipped") is not None:
                skipped += 1
            else:
                passed += 1
        if seen == 0:
            failed += 1
            failures.append((name, "no test cases", "the test binary crashed, timed out or ran nothing"))
    for name, label, text in failures:
        print("FAILED %s: %s" % (name, label))
        for line in text.splitlines()[:25]:
            print("    " + line)
    print("result files: %d in %s" % (len(files), results_dir))
    line = "%d passed, %d failed" % (passed, failed)
    if skipped:
        line += ", %d skipped" % skipped
    print(line)
    return 0 if passed > 0 and failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "catkin_ws/build/test_results"))
