"""The exported grammars, run by real grammar engines: Lark's Earley parser reads
`asmc grammar --format lark`, and the `gbnf` package (a pure-Python engine of llama.cpp's GBNF)
reads `asmc grammar --format gbnf`. Both must accept every shipped rule file and every test
input that a model could have written (no error from the checker, the header present), and
reject every file of tests/grammar/invalid.

Run by .ci/run after `cargo build` (ASMC names the binary; default target/debug/asmc)."""
import json
import os
import pathlib
import subprocess

import gbnf
import lark
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
ASMC = os.environ.get("ASMC", str(ROOT / "target" / "debug" / "asmc"))
INVALID_DIR = ROOT / "tests" / "grammar" / "invalid"


def asmc(*args):
    return subprocess.run([ASMC, *map(str, args)], check=True, capture_output=True, text=True).stdout


def read(path):
    # Not read_text(): universal newlines would turn the CRLF inputs into LF ones.
    return path.read_bytes().decode("utf-8")


def written_by_a_model(paths):
    """The files the grammar must accept: no error, and the header, which the checker only warns
    about but the grammar requires."""
    # `asmc check` exits 1 when some file has errors; the JSON still covers every file.
    report = subprocess.run([ASMC, "check", "--format", "json", *map(str, paths)], capture_output=True, text=True)
    assert report.returncode in (0, 1), report.stderr
    accepted = set()
    for entry in json.loads(report.stdout)["files"]:
        diagnostics = entry["diagnostics"]
        if not any(d["severity"] == "error" or d["code"] == "W0001" for d in diagnostics):
            accepted.add(pathlib.Path(entry["file"]))
    return [p for p in paths if p in accepted]


SHIPPED = sorted([*(ROOT / "examples").glob("*.asm"), *(ROOT / "stdlib").glob("**/*.asm")])
TEST_INPUTS = sorted(p for p in (ROOT / "tests").glob("**/*.asm") if p.parent != INVALID_DIR)
INVALID = sorted(INVALID_DIR.glob("*.asm"))
VALID_TEST_INPUTS = written_by_a_model(TEST_INPUTS)


def name(path):
    return str(path.relative_to(ROOT))


@pytest.fixture(scope="module")
def lark_parser():
    return lark.Lark(asmc("grammar", "--format", "lark"), parser="earley")


@pytest.fixture(scope="module")
def gbnf_grammar():
    text = asmc("grammar", "--format", "gbnf")
    gbnf.GBNF(text)  # raises GrammarParseError unless every rule is well formed and defined
    return text


def lark_accepts(parser, text):
    try:
        parser.parse(text)
    except lark.exceptions.UnexpectedInput:
        return False
    return True


def gbnf_accepts(grammar, text):
    try:
        state = gbnf.GBNF(grammar, text)
    except gbnf.InputParseError:
        return False
    # Every character was allowed; the text is a whole file if the grammar may end here.
    return any(isinstance(rule, gbnf.RuleEnd) for rule in state)


def test_the_corpora_are_there():
    assert len(SHIPPED) >= 7 and len(INVALID) >= 10
    # The clean inputs of tests/check, tests/fmt, tests/compile, tests/lsp and tests/grammar/valid.
    assert len(VALID_TEST_INPUTS) >= 15, VALID_TEST_INPUTS
    assert all(p in VALID_TEST_INPUTS for p in (ROOT / "tests" / "grammar" / "valid").glob("*.asm"))


@pytest.mark.parametrize("path", SHIPPED + VALID_TEST_INPUTS, ids=name)
def test_a_valid_file_is_accepted(path, lark_parser, gbnf_grammar):
    text = read(path)
    assert lark_accepts(lark_parser, text), "Lark rejects it"
    assert gbnf_accepts(gbnf_grammar, text), "the GBNF engine rejects it"


@pytest.mark.parametrize("path", INVALID, ids=name)
def test_an_invalid_file_is_rejected(path, lark_parser, gbnf_grammar):
    text = read(path)
    assert not lark_accepts(lark_parser, text), "Lark accepts it"
    assert not gbnf_accepts(gbnf_grammar, text), "the GBNF engine accepts it"


@pytest.mark.parametrize("path", TEST_INPUTS, ids=name)
def test_lark_and_gbnf_accept_the_same_files(path, lark_parser, gbnf_grammar):
    """The two prints of one grammar agree, also on the near misses of the checker's corpus."""
    text = read(path)
    assert lark_accepts(lark_parser, text) == gbnf_accepts(gbnf_grammar, text)
