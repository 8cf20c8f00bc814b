"""Tests of the summary and format-check scripts of the test command."""
import importlib.util
import pathlib
import subprocess
import sys

import pytest

SCRIPTS = pathlib.Path(__file__).resolve().parent.parent


def load(name):
    spec = importlib.util.spec_from_file_location(name, SCRIPTS / (name + '.py'))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


test_summary = load('test_summary')
check_format = load('check_format')

# A newer gtest writes <testsuites> around <testsuite>; catkin_test_results counts both.
GTEST_XML = """<?xml version="1.0"?>
<testsuites tests="3" failures="1">
  <testsuite name="A" tests="3" failures="1">
    <testcase name="ok" classname="A"/>
    <testcase name="bad" classname="A"><failure message="x"/></testcase>
    <testcase name="off" classname="A" status="notrun"/>
  </testsuite>
</testsuites>"""

ROSTEST_XML = """<testsuite tests="1"><testcase classname="r" name="node"/></testsuite>"""
ROSUNIT_XML = """<testsuite tests="2"><testcase classname="u" name="one"/>
<testcase classname="u" name="two"><error message="boom"/></testcase></testsuite>"""


@pytest.fixture
def results(tmp_path):
    (tmp_path / 'pkg').mkdir()
    (tmp_path / 'pkg' / 'gtest-a.xml').write_text(GTEST_XML)
    (tmp_path / 'pkg' / 'rostest-r.xml').write_text(ROSTEST_XML)
    (tmp_path / 'pkg' / 'rosunit-u.xml').write_text(ROSUNIT_XML)
    return tmp_path


def test_counts_each_case_once(results):
    per_kind, failed = test_summary.summarise(results)
    assert per_kind['gtest'] == test_summary.Counts(run=3, passed=1, failed=1, skipped=1)
    assert per_kind['rosunit'] == test_summary.Counts(run=2, passed=1, failed=1, skipped=0)
    assert sorted(failed) == ['pkg/gtest-a.xml: A.bad', 'pkg/rosunit-u.xml: u.two']


def test_exit_code_reports_failures(results, capsys):
    assert test_summary.main(['x', str(results)]) == 1
    out = capsys.readouterr().out
    assert 'TOTAL        5 run     2 passed     2 failed     1 skipped' in out


def test_rostest_wrapper_counts_only_when_the_node_failed(tmp_path, capsys):
    (tmp_path / 'rostest-r.xml').write_text(
        '<testsuite><testcase classname="r" name="n"><failure message="no results"/>'
        '</testcase></testsuite>')
    assert test_summary.main(['x', str(tmp_path)]) == 1
    assert 'TOTAL        1 run     0 passed     1 failed' in capsys.readouterr().out


def test_unreadable_result_is_a_failure(tmp_path):
    (tmp_path / 'gtest-broken.xml').write_text('<testsuite><testcase')
    per_kind, failed = test_summary.summarise(tmp_path)
    assert per_kind['gtest'].failed == 1
    assert 'unreadable' in failed[0]


def test_all_passing_exits_zero(tmp_path):
    (tmp_path / 'gtest-a.xml').write_text('<testsuite><testcase classname="a" name="b"/></testsuite>')
    assert test_summary.main(['x', str(tmp_path)]) == 0


@pytest.mark.skipif(subprocess.run(['which', 'clang-format'], capture_output=True).returncode,
                    reason='clang-format not installed')
def test_format_check_flags_unformatted_files(tmp_path):
    (tmp_path / 'src').mkdir()
    (tmp_path / 'src' / 'good.cpp').write_text('int main() { return 0; }\n')
    (tmp_path / 'src' / 'bad.cpp').write_text('int  main( ){return 0;}\n')
    (tmp_path / '.clang-format').write_text('BasedOnStyle: Google\n')
    out = tmp_path / 'format.xml'
    assert check_format.main(['x', str(out), str(tmp_path)]) == 1
    per_kind, failed = test_summary.summarise(tmp_path)
    assert per_kind['other'] == test_summary.Counts(run=2, passed=1, failed=1, skipped=0)
    assert failed == ['format.xml: clang-format.src/bad.cpp']


record_result = load('record_result')


def test_record_result_writes_a_passing_case(tmp_path):
    out = tmp_path / 'check-ok.xml'
    assert record_result.record(out, 'ok', [sys.executable, '-c', 'print("fine")']) == 0
    per_kind, failed = test_summary.summarise(tmp_path)
    assert per_kind['check'] == test_summary.Counts(run=1, passed=1, failed=0, skipped=0)
    assert (tmp_path / 'check-ok.log').read_text().strip() == 'fine'


def test_record_result_keeps_the_failing_output(tmp_path):
    out = tmp_path / 'check-bad.xml'
    code = record_result.record(out, 'bad', [sys.executable, '-c',
                                             'import sys; print("went wrong"); sys.exit(3)'])
    assert code == 3
    per_kind, failed = test_summary.summarise(tmp_path)
    assert failed == ['check-bad.xml: bad.bad']
    assert 'went wrong' in out.read_text()


def test_record_result_reports_a_missing_program(tmp_path):
    assert record_result.record(tmp_path / 'check-x.xml', 'x', ['/nonexistent/tool']) == 127
