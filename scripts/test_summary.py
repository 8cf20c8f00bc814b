#!/usr/bin/python3
"""Prints one summary of all JUnit results under a test_results folder.

catkin_test_results gives the verdict; this adds a count that does not double-count the
nested <testsuites> of newer gtest versions, and names every failed case.
Usage: test_summary.py TEST_RESULTS_DIR
"""
import collections
import pathlib
import sys
import xml.etree.ElementTree as ET

Counts = collections.namedtuple('Counts', 'run passed failed skipped')


def kind_of(path):
    """gtest, rostest, rosunit, pytest, format, ... from the file name prefix."""
    return path.name.split('-', 1)[0] if '-' in path.name else 'other'


def cases_of(path):
    """Yields (name, outcome) for every test case of one JUnit file."""
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as error:
        yield ('%s (unreadable result file: %s)' % (path.name, error), 'failed')
        return
    for case in root.iter('testcase'):
        name = '%s.%s' % (case.get('classname', ''), case.get('name', ''))
        if case.find('failure') is not None or case.find('error') is not None:
            yield (name, 'failed')
        elif case.find('skipped') is not None or case.get('status') == 'notrun':
            yield (name, 'skipped')
        else:
            yield (name, 'passed')


def summarise(results_dir):
    """Returns ({kind: Counts}, [failed case names])."""
    per_kind = collections.defaultdict(lambda: [0, 0, 0, 0])
    failed = []
    for path in sorted(pathlib.Path(results_dir).rglob('*.xml')):
        kind = kind_of(path)
        for name, outcome in cases_of(path):
            c = per_kind[kind]
            c[0] += 1
            c[{'passed': 1, 'failed': 2, 'skipped': 3}[outcome]] += 1
            if outcome == 'failed':
                failed.append('%s: %s' % (path.relative_to(results_dir), name))
    return {k: Counts(*v) for k, v in per_kind.items()}, failed


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    per_kind, failed = summarise(argv[1])
    # A rostest file wraps the rosunit results of its test nodes: it is reported, not added.
    total = [0, 0, 0, 0]
    print('==================== test summary ====================')
    for kind in sorted(per_kind):
        c = per_kind[kind]
        note = ' (test nodes; their cases are counted under rosunit)' if kind == 'rostest' else ''
        print('%-8s %5d run %5d passed %5d failed %5d skipped%s' % (kind, *c, note))
        if kind != 'rostest':
            total = [a + b for a, b in zip(total, c)]
        else:
            total[0] += c.failed
            total[2] += c.failed
    print('TOTAL    %5d run %5d passed %5d failed %5d skipped' % tuple(total))
    for name in failed:
        print('FAILED   ' + name)
    print('=======================================================')
    return 1 if total[2] else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
