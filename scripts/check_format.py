#!/usr/bin/python3
"""Checks every C++ file of the workspace against .clang-format.

Writes a JUnit file (one test case per file) so the result is counted with the other tests.
Usage: check_format.py RESULTS_XML [ROOT]
"""
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET

CPP_SUFFIXES = {'.cpp', '.cc', '.h', '.hpp'}
SOURCE_DIRS = ('src', 'test')


def cpp_files(root):
    for top in SOURCE_DIRS:
        base = root / top
        if base.is_dir():
            for path in sorted(base.rglob('*')):
                if path.suffix in CPP_SUFFIXES and path.is_file():
                    yield path


def check(path):
    """Returns None when formatted, else clang-format's complaint."""
    result = subprocess.run(['clang-format', '--dry-run', '--Werror', str(path)],
                            capture_output=True, text=True)
    if result.returncode == 0:
        return None
    return result.stderr.strip() or 'clang-format exited with %d' % result.returncode


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    out = pathlib.Path(argv[1])
    root = pathlib.Path(argv[2] if len(argv) > 2 else '.').resolve()
    suite = ET.Element('testsuite', name='clang-format')
    failures = 0
    files = list(cpp_files(root))
    for path in files:
        rel = str(path.relative_to(root))
        case = ET.SubElement(suite, 'testcase', classname='clang-format', name=rel)
        complaint = check(path)
        if complaint:
            failures += 1
            failure = ET.SubElement(case, 'failure', message='not clang-formatted: ' + rel)
            failure.text = complaint[:4000]
            print('format: %s is not clang-formatted (fix: clang-format -i %s)' % (rel, rel))
    suite.set('tests', str(len(files)))
    suite.set('failures', str(failures))
    suite.set('errors', '0')
    out.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(suite).write(out, encoding='utf-8', xml_declaration=True)
    print('format: %d C++ files checked, %d not formatted' % (len(files), failures))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
