"""Differential test of the driver's NMEA parser against pynmea2 (python3-nmea2).

pynmea2 is the reference for the sentence layer (checksum, talker, formatter, fields);
the heading rules of NMEA 0183 that the driver enforces on top (number syntax, ranges,
E/W indicators, reference markers) are restated here from the standard, independently of
the C++ code. The corpus is test/nmea_corpus.txt (real-world heading sentences, other
sentences of a shared bus, edge cases) plus seeded byte-level corruptions of every valid
sentence. The driver's parser runs through the nmea_parse tool.

Where pynmea2 is more permissive than NMEA 0183 the driver rejects by design; each such
case is recognised by a rule below, counted and asserted to be a rejection:
  - no '$' at the start, or whitespace before it or after the checksum;
  - lower-case or '_' characters in the address field;
  - non-printable, non-ASCII or reserved characters ($ ! \\ ~) inside the sentence.
"""
import binascii
import collections
import os
import pathlib
import random
import re
import subprocess

import pynmea2
import pytest

HERE = pathlib.Path(__file__).resolve().parent
NMEA_DECIMAL = re.compile(r'^-?(\d+\.?\d*|\.\d+)$')
RESERVED = set('$!\\~')


def find_tool():
    if os.environ.get('ROBOT_DRIVER_NMEA_PARSE'):
        return os.environ['ROBOT_DRIVER_NMEA_PARSE']
    try:
        from catkin.find_in_workspaces import find_in_workspaces
        found = find_in_workspaces(['libexec'], project='robot_driver', path='nmea_parse',
                                   first_match_only=True)
        if found:
            return found[0]
    except ImportError:
        pass
    root = HERE.parents[2]
    for devel in ('devel', 'devel_sanitize'):
        candidate = root / devel / 'lib' / 'robot_driver' / 'nmea_parse'
        if candidate.exists():
            return str(candidate)
    pytest.fail('nmea_parse not found: build robot_driver or set ROBOT_DRIVER_NMEA_PARSE')


def ours(sentences):
    """The driver's verdicts, one tuple per sentence (bytes)."""
    tool = find_tool()
    hexes = '\n'.join(binascii.hexlify(s).decode() for s in sentences) + '\n'
    out = subprocess.run([tool, '--hex'], input=hexes, capture_output=True, text=True,
                         check=True).stdout.splitlines()
    assert len(out) == len(sentences)
    return [tuple(line.split('\t')) for line in out]


def decimal(text):
    text = text.strip(' ')
    if not text:
        return 'empty'
    if not NMEA_DECIMAL.match(text):
        return 'bad'
    return float(text)


def signed(value, direction):
    """NMEA magnitude + E/W -> east-positive float, None for unknown, or an error name."""
    value, direction = value.strip(' '), direction.strip(' ')
    if not value:
        return None if direction in ('', 'E', 'W') else 'bad E/W indicator'
    v = decimal(value)
    if v == 'bad':
        return 'bad number'
    if not 0.0 <= v <= 180.0:
        return 'value out of range'
    if direction not in ('E', 'W'):
        return 'bad E/W indicator'
    return v if direction == 'E' else -v


def heading_rules(kind, data):
    """NMEA 0183 heading sentence rules on pynmea2's fields: ('ok', h, dev, var) or error."""
    needed = 5 if kind == 'HDG' else 2
    if len(data) < needed:
        return ('heading_error', 'missing fields')
    h = decimal(data[0])
    if h == 'empty':
        return ('heading_error', 'empty heading')
    if h == 'bad':
        return ('heading_error', 'bad number')
    if not 0.0 <= h <= 360.0:
        return ('heading_error', 'value out of range')
    h = 0.0 if h == 360.0 else h
    dev = var = None
    if kind == 'HDG':
        dev = signed(data[1], data[2])
        if isinstance(dev, str):
            return ('heading_error', dev)
        var = signed(data[3], data[4])
        if isinstance(var, str):
            return ('heading_error', var)
    else:
        marker = data[1].strip(' ')
        if marker not in ('', 'M' if kind == 'HDM' else 'T'):
            return ('heading_error', 'bad reference indicator')
    return ('ok', h, dev, var)


def reference(sentence):
    """pynmea2's verdict, with the heading rules applied to its fields."""
    text = sentence.decode('latin-1')
    try:
        msg = pynmea2.parse(text, check=True)
    except pynmea2.ChecksumError:
        return ('sentence_error', 'checksum')
    except pynmea2.SentenceTypeError:
        # A well-formed sentence of a type pynmea2 does not know: fine at sentence level.
        address = text.strip().lstrip('$').split(',')[0]
        return ('ok', address[:2], address[2:5], None, None, None)
    except pynmea2.ParseError:
        return ('sentence_error', 'parse')
    if isinstance(msg, pynmea2.ProprietarySentence):
        return ('ok', 'P', msg.manufacturer, None, None, None)
    talker = getattr(msg, 'talker', '')
    kind = getattr(msg, 'sentence_type', '')
    if kind not in ('HDG', 'HDM', 'HDT'):
        return ('ok', talker, kind, None, None, None)
    rules = heading_rules(kind, msg.data)
    if rules[0] != 'ok':
        return rules
    h, dev, var = rules[1:]
    # pynmea2's own typed value must agree with the decimal read here.
    assert float(msg.heading) % 360.0 == pytest.approx(h)
    return ('ok', talker, kind, h, dev, var)


def divergence(sentence):
    """Why NMEA 0183 (and the driver) rejects a sentence pynmea2 may accept, or None."""
    if not sentence.startswith(b'$'):
        return 'no leading $'
    body = sentence.rstrip(b'\r\n')
    if body != body.rstrip(b' \t'):
        return 'whitespace after the checksum'
    if any(b < 0x20 or b > 0x7E for b in body):
        return 'non-printable or non-ASCII byte'
    text = body.decode('ascii')
    star = text.find('*')
    inside = text[1:star if star >= 0 else len(text)]
    if any(c in RESERVED for c in inside):
        return 'reserved character'
    address = inside.split(',')[0]
    if any(not (c.isdigit() or 'A' <= c <= 'Z') for c in address):
        return 'lower-case or _ in the address'
    return None


def parse_ours(result):
    if result[0] != 'ok':
        return result[:2]
    num = lambda s: None if s == '-' else float(s)  # noqa: E731
    return ('ok', result[1], result[2], num(result[3]), num(result[4]), num(result[5]))


def corpus():
    lines = (HERE / 'nmea_corpus.txt').read_text(encoding='ascii').split('\n')
    return [l.encode('ascii') for l in lines if l and not l.startswith('#')]


def corruptions(sentence, rng, count):
    """Seeded byte-level damage as a serial line produces it."""
    out = []
    for _ in range(count):
        s = bytearray(sentence)
        kind = rng.randrange(9)
        i = rng.randrange(len(s))
        if kind == 0:
            s[i] ^= 1 << rng.randrange(8)             # bit flip
        elif kind == 1:
            del s[i]                                  # lost byte
        elif kind == 2:
            s.insert(i, rng.randrange(256))           # spurious byte
        elif kind == 3:
            s = s[:i]                                 # truncated
        elif kind == 4 and i + 1 < len(s):
            s[i], s[i + 1] = s[i + 1], s[i]           # swapped bytes
        elif kind == 5:
            s[i] = rng.choice(b'0123456789.,*$-EW ')  # a plausible wrong character
        elif kind == 6 and b'*' in s:
            star = s.index(b'*')                      # checksum digits in lower case
            s[star + 1:] = bytes(s[star + 1:]).lower()
        elif kind == 7 and b'*' in s:
            s = s[:s.index(b'*')]                     # checksum stripped
        else:
            s = bytearray(rng.choice([b'', b'\x00', b'\xff', b'$']) + bytes(s))
        if s:
            out.append(bytes(s))
    return out


@pytest.fixture(scope='module')
def cases():
    rng = random.Random(20250601)
    valid = corpus()
    generated = []
    for h in range(0, 3600, 37):  # headings with 0-3 decimals, all sentence kinds
        deg = h / 10.0
        for body in ('HCHDG,%.1f,,,,' % deg, 'HCHDG,%.1f,%.1f,E,%.2f,W' % (deg, h % 7, h % 13),
                     'HCHDM,%.0f,M' % (deg // 1), 'HEHDT,%.3f,T' % deg, 'IIHDM,%.2f,M' % deg):
            generated.append(pynmea2.NMEASentence.checksum(body))
            generated[-1] = ('$%s*%02X' % (body, generated[-1])).encode()
    sentences = valid + generated
    damaged = [c for s in sentences for c in corruptions(s, rng, 12)]
    everything = sentences + damaged
    return list(zip(everything, ours(everything)))


def test_parser_agrees_with_pynmea2(cases):
    counts = collections.Counter()
    disagreements = []
    for sentence, result in cases:
        mine = parse_ours(result)
        ref = reference(sentence)
        why = divergence(sentence)
        if why:
            counts['divergence: ' + why] += 1
            if ref[0] == 'ok':
                counts['pynmea2 accepts, NMEA 0183 does not'] += 1
            if mine[0] == 'ok':
                disagreements.append((sentence, mine, ref, 'accepted despite: ' + why))
            continue
        counts['compared'] += 1
        if ref[0] == 'ok' and mine[0] == 'ok':
            counts['both accept'] += 1
            if mine[1:3] != ref[1:3] or any(
                    (a is None) != (b is None) or (a is not None and abs(a - b) > 1e-9)
                    for a, b in zip(mine[3:], ref[3:])):
                disagreements.append((sentence, mine, ref, 'different values'))
        elif ref[0] != 'ok' and mine[0] != 'ok':
            counts['both reject'] += 1
            if ref == ('sentence_error', 'checksum') and mine[1] not in (
                    'bad checksum', 'missing checksum'):
                disagreements.append((sentence, mine, ref, 'checksum verdict'))
            if ref[0] == 'heading_error' and mine != ref:
                disagreements.append((sentence, mine, ref, 'heading error reason'))
        else:
            disagreements.append((sentence, mine, ref, 'accept/reject'))
    print('\n'.join('%s: %d' % kv for kv in sorted(counts.items())))
    assert not disagreements, '\n'.join(
        '%r: ours %s, pynmea2 %s (%s)' % d for d in disagreements[:20])
    # The corpus must exercise both verdicts and every divergence rule.
    assert counts['both accept'] > 500
    assert counts['both reject'] > 1000
    for rule in ('no leading $', 'non-printable or non-ASCII byte',
                 'lower-case or _ in the address', 'whitespace after the checksum'):
        assert counts['divergence: ' + rule] > 0, rule


def test_real_world_sentences(cases):
    results = dict(cases)
    assert parse_ours(results[b'$HCHDG,98.3,0.0,E,12.6,W*57']) == (
        'ok', 'HC', 'HDG', 98.3, 0.0, -12.6)
    assert parse_ours(results[b'$HCHDG,101.1,,,7.1,W*3C']) == (
        'ok', 'HC', 'HDG', 101.1, None, -7.1)
    assert parse_ours(results[b'$GPHDT,274.07,T*03'])[:4] == ('ok', 'GP', 'HDT', 274.07)
    assert parse_ours(results[b'$HCHDM,238.5,M*29']) == ('sentence_error', 'bad checksum')
