#!/usr/bin/python3
"""Runs a command and records its outcome as a one-case JUnit file.

For checks that are not gtest, pytest or rostest (the colcon build, fuzzers, ...), so that
they are counted in the test summary and seen by catkin_test_results.
Usage: record_result.py RESULT.xml CASE_NAME -- COMMAND [ARG...]
The command's output goes to RESULT.log beside the XML; its exit code is returned.
"""
import pathlib
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

TAIL_CHARS = 6000


def record(result_xml, name, command):
    result_xml = pathlib.Path(result_xml)
    result_xml.parent.mkdir(parents=True, exist_ok=True)
    log_path = result_xml.with_suffix('.log')
    start = time.monotonic()
    with open(log_path, 'w') as log:
        try:
            code = subprocess.call(command, stdout=log, stderr=subprocess.STDOUT)
        except OSError as error:
            log.write('cannot run %s: %s\n' % (command[0], error))
            code = 127
    elapsed = time.monotonic() - start
    suite = ET.Element('testsuite', name=name, tests='1', failures='0' if code == 0 else '1',
                       errors='0', time='%.3f' % elapsed)
    case = ET.SubElement(suite, 'testcase', classname=name, name=name, time='%.3f' % elapsed)
    if code != 0:
        failure = ET.SubElement(case, 'failure',
                                message='%s exited with %d (log: %s)' % (name, code, log_path))
        failure.text = log_path.read_text(errors='replace')[-TAIL_CHARS:]
    ET.ElementTree(suite).write(result_xml, encoding='utf-8', xml_declaration=True)
    return code


def main(argv):
    if len(argv) < 5 or argv[3] != '--':
        print(__doc__.strip(), file=sys.stderr)
        return 2
    code = record(argv[1], argv[2], argv[4:])
    print('%s: %s' % (argv[2], 'ok' if code == 0 else 'FAILED (exit %d)' % code))
    return code


if __name__ == '__main__':
    sys.exit(main(sys.argv))
