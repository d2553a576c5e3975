"""docs/python.md runs: every ```python and ```sh block of the page is executed, in page
order, and every output the page shows is the output produced.

The page's conventions (stated in the HTML comment at its top):
- The python blocks share one namespace, the whole page's, as one Python session would
  (a later section uses the `mg`, `np` and `arch` of an earlier one).
- A shown output is a `# -> EXPECTED` comment at the end of an expression statement:
  repr(value) must match EXPECTED, where `...` matches any text (doctest's ELLIPSIS) and
  runs of whitespace compare equal. `# ->` on any other statement is an error of the page.
- Blocks run with the working directory a fresh folder holding links to the repository's
  architectures/, examples/ and python/ and to the build tree as build/, so the page's
  relative paths work and what it writes (results/...) lands in a temporary folder.
- A block that cannot run in a test is marked by `<!-- not run: REASON -->` on the line
  before its fence; every unmarked block must run (a failure names the block's line).
"""
import ast
import doctest
import io
import os
import re
import subprocess
import tokenize

import pytest

FENCE = re.compile(r"^```(\w*)\s*$")
NOT_RUN = re.compile(r"^<!--\s*not run:\s*(\S.*?)\s*-->$")
ARROW = re.compile(r"#\s*->\s?(.*)$")


def blocks_of(text):
    """(language, first line number of the code, code, not-run reason or None) per block."""
    out, lines, i = [], text.splitlines(), 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m or not m.group(1):
            i += 1
            continue
        lang, start = m.group(1), i + 1
        j = start
        while j < len(lines) and lines[j].strip() != "```":
            j += 1
        assert j < len(lines), f"docs/python.md:{i + 1}: unclosed ``` block"
        k = i - 1
        while k >= 0 and not lines[k].strip():
            k -= 1
        mark = NOT_RUN.match(lines[k].strip()) if k >= 0 else None
        out.append((lang, start + 1, "\n".join(lines[start:j]) + "\n",
                    mark.group(1) if mark else None))
        i = j + 1
    return out


def arrows(code):
    """{line: expected text} of the `# -> ...` comments (line numbers from 1)."""
    found = {}
    for tok in tokenize.generate_tokens(io.StringIO(code).readline):
        if tok.type == tokenize.COMMENT:
            m = ARROW.match(tok.string)
            if m:
                found[tok.start[0]] = m.group(1).strip()
    return found


CHECKER = doctest.OutputChecker()
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def run_python(code, first_line, namespace):
    """Runs the block statement by statement; checks each `# -> ` against repr(value)."""
    tree = ast.parse(code, filename=f"docs/python.md:{first_line}")
    expected = arrows(code)
    for stmt in tree.body:
        where = f"docs/python.md:{first_line + stmt.lineno - 1}"
        want = expected.pop(stmt.end_lineno, None)
        # The arrow belongs to the last statement of its line (`a; b  # -> x` checks b).
        later_on_line = any(s.lineno == stmt.end_lineno and s is not stmt and
                            s.col_offset > stmt.col_offset for s in tree.body)
        if want is not None and later_on_line:
            expected[stmt.end_lineno] = want
            want = None
        if want is None:
            exec(compile(ast.Module([stmt], []), where, "exec"), namespace)
            continue
        assert isinstance(stmt, ast.Expr), f"{where}: '# -> {want}' follows a statement " \
                                           "that is not an expression"
        got = repr(eval(compile(ast.Expression(stmt.value), where, "eval"), namespace))
        assert CHECKER.check_output(want, got, FLAGS), \
            f"{where}: the page shows {want!r}, the code gives {got!r}"
    assert not expected, f"docs/python.md: '# -> ' comments on no statement's last line: " \
                         f"{sorted(first_line + n - 1 for n in expected)}"


@pytest.fixture(scope="module")
def page(repo):
    return (repo / "docs" / "python.md").read_text()


def test_the_page_states_its_conventions(page):
    assert page.lstrip().startswith("<!--") and "# ->" in page.split("-->")[0] \
        and "not run:" in page.split("-->")[0]


def test_every_block_runs_and_shows_what_it_gives(page, repo, build_dir, tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    for name in ("architectures", "examples", "python"):
        (work / name).symlink_to(repo / name)
    (work / "build").symlink_to(build_dir)
    namespace = {"__name__": "__docs__"}
    ran = 0
    old = os.getcwd()
    os.chdir(work)
    try:
        for lang, line, code, not_run in blocks_of(page):
            if not_run is not None:
                continue
            assert lang in ("python", "sh"), f"docs/python.md:{line}: a ```{lang} block " \
                                             "(run are python and sh; mark others)"
            if lang == "python":
                run_python(code, line, namespace)
            else:
                r = subprocess.run(["bash", "-euo", "pipefail", "-c", code], cwd=work,
                                   capture_output=True, text=True, timeout=120)
                assert r.returncode == 0, f"docs/python.md:{line}: exit {r.returncode}\n" \
                                          f"{r.stdout}\n{r.stderr}"
            ran += 1
    finally:
        os.chdir(old)
    assert ran >= 6


def test_the_checker_fails_on_a_wrong_output_and_an_unmarked_failing_block():
    ns = {}
    run_python("x = 2\nx + 1  # -> 3\n", 1, ns)
    run_python("[x] * 9  # -> [2, 2, ...]\n", 1, ns)
    with pytest.raises(AssertionError, match=r"docs/python.md:11: the page shows '4', "
                                             r"the code gives '3'"):
        run_python("x + 1  # -> 4\n", 11, ns)
    with pytest.raises(AssertionError, match="not an expression"):
        run_python("y = 1  # -> 1\n", 1, ns)
    with pytest.raises(ZeroDivisionError):
        run_python("1 / 0\n", 1, ns)
    text = "a\n<!-- not run: slow -->\n```sh\nsleep 1000\n```\n\n```python\n1 / 0\n```\n"
    assert [(b[0], b[1], b[3]) for b in blocks_of(text)] == [("sh", 4, "slow"),
                                                             ("python", 8, None)]
