#!/usr/bin/env python3
"""Runs every shell example of README.md and docs/*.md and compares what it prints with what the page shows.

An example is a fenced code block (``` or ~~~) with lines starting with `$ `. The block must begin with
such a line; each `$ ` line is a command, and the lines after it, up to the next `$ ` line or the end of
the block, are what that command prints (stdout and stderr together, as a terminal shows them).

Each block runs as one unit, its commands in order, each through `bash -o pipefail -c`, in a fresh
temporary directory holding symlinks to the repository's `scenes`, `tests`, `docs`, `bench` and `scripts`
folders (nothing else: `out/` and whatever else an example writes stay in the temporary directory). The
directory of `--tracer` is first on PATH, so the examples' bare `tracer` is the one under test. Standard
input is empty. A trailing `# comment` on a command line (outside quotes) is stripped before it runs.
Exit statuses are not compared: an error example shows its message, and the message is compared.

Comparison is exact, line by line, except that trailing whitespace on a line is ignored and:
  - a line `...` alone in the expected output matches any number of lines (zero included);
  - `<...>` inside an expected line matches any text within that line (timings, rays/s, an absolute
    path the program prints whatever it is given).
Nothing else is special. Use the markers only for output that honestly varies from run to run or from
machine to machine.

A block opts out only with an HTML comment on the last non-blank line before its opening fence,
`<!-- not run: REASON -->`, REASON saying why (it takes minutes, it needs something CI lacks). Such blocks
are listed as skipped; an opt-out without a reason fails.

Each mismatch is printed as a unified diff headed by the file and line of the block and of the command,
with matched wildcard lines shown as the text they matched. The last line is `N passed, M failed`
(blocks); the exit status is 1 if any block failed, 2 for bad arguments.

Usage: doc_examples_test.py --tracer PATH/TO/tracer [--root REPO] [--only FILE[:LINE]]...
"""
import argparse
import difflib
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

LINKED_FOLDERS = ("scenes", "tests", "docs", "bench", "scripts")
COMMAND_TIMEOUT_S = 120
FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
NOT_RUN = re.compile(r"^\s*<!--\s*not run\s*(?::\s*(.*?))?\s*-->\s*$")
ANY_LINES = "..."
ANY_TEXT = "<...>"


class Command:
    def __init__(self, line_no, text, expected):
        self.line_no = line_no  # 1-based line of the `$ ` line in the file
        self.text = text  # as shown, without the `$ `
        self.expected = expected  # the lines shown after it


class Block:
    def __init__(self, path, line_no):
        self.path = path  # relative to the root, for messages
        self.line_no = line_no  # 1-based line of the opening fence
        self.commands = []
        self.skip_reason = None  # the `not run` reason, if any
        self.problem = None  # a malformed block: reported as a failure

    def where(self):
        return f"{self.path}:{self.line_no}"


def parse_blocks(path, rel):
    lines = path.read_text(encoding="utf-8").split("\n")
    blocks = []
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        fence = m.group(1)
        start = i
        body = []
        i += 1
        while i < len(lines):
            close = FENCE.match(lines[i])
            if close and close.group(1)[0] == fence[0] and len(close.group(1)) >= len(fence) and \
                    lines[i].strip() == close.group(1):
                break
            body.append(lines[i])
            i += 1
        i += 1  # past the closing fence (or the end of the file)
        if not any(b.startswith("$ ") for b in body):
            continue
        block = Block(rel, start + 1)
        before = start - 1
        while before >= 0 and not lines[before].strip():
            before -= 1
        if before >= 0:
            nr = NOT_RUN.match(lines[before])
            if nr:
                if nr.group(1):
                    block.skip_reason = nr.group(1)
                else:
                    block.problem = "`<!-- not run -->` needs a reason: `<!-- not run: why -->`"
        if not body[0].startswith("$ "):
            block.problem = f"line {start + 2}: the block's first line is not a `$ ` command, so it is not checked"
        for k, text in enumerate(body):
            line_no = start + 2 + k
            if text.startswith("$ "):
                block.commands.append(Command(line_no, text[2:], []))
            elif block.commands:
                block.commands[-1].expected.append(text)
        blocks.append(block)
    return blocks


def strip_comment(command):
    """The command without a trailing `# comment` (a `#` starting a word outside quotes, as bash reads it)."""
    quote = None
    word_start = True  # at the line's start, after unquoted unescaped blanks or an operator
    k = 0
    while k < len(command):
        c = command[k]
        if quote:
            if c == "\\" and quote == '"':
                k += 1
            elif c == quote:
                quote = None
            word_start = False
        elif c == "\\":
            k += 1
            word_start = False
        elif c in "'\"":
            quote = c
            word_start = False
        elif c in " \t":
            word_start = True
        elif c == "#" and word_start:
            return command[:k].rstrip()
        else:
            word_start = c in ";&|()<>"
        k += 1
    return command.rstrip()


def line_matches(expected, actual):
    if ANY_TEXT not in expected:
        return expected == actual
    pattern = ".*".join(re.escape(part) for part in expected.split(ANY_TEXT))
    return re.fullmatch(pattern, actual, re.DOTALL) is not None


def compare(expected, actual):
    """(ok, shown): whether the actual lines match the expected ones, and the expected lines with each
    wildcard replaced by what it matched on the best alignment (for a diff that shows only real changes)."""
    expected = [e.rstrip() for e in expected]
    actual = [a.rstrip() for a in actual]
    n, m = len(expected), len(actual)
    if n * m > 4_000_000:  # a runaway output: no alignment, a plain diff
        return expected == actual, expected
    inf = n + m + 1
    # cost[i][j]: fewest unmatched lines aligning expected[i:] with actual[j:]
    cost = [[inf] * (m + 1) for _ in range(n + 1)]
    cost[n][m] = 0
    for i in range(n, -1, -1):
        for j in range(m, -1, -1):
            if i == n and j == m:
                continue
            best = inf
            if i < n and expected[i] == ANY_LINES:
                best = cost[i + 1][j]
                if j < m:
                    best = min(best, cost[i][j + 1])
            if i < n and j < m and expected[i] != ANY_LINES and line_matches(expected[i], actual[j]):
                best = min(best, cost[i + 1][j + 1])
            if i < n:
                best = min(best, 1 + cost[i + 1][j])
            if j < m:
                best = min(best, 1 + cost[i][j + 1])
            cost[i][j] = best
    if cost[0][0] == 0:
        return True, actual
    shown = []
    i = j = 0
    while i < n or j < m:
        c = cost[i][j]
        if i < n and expected[i] == ANY_LINES:
            if j < m and cost[i][j + 1] == c:
                shown.append(actual[j])
                j += 1
                continue
            if cost[i + 1][j] == c:
                i += 1
                continue
        if i < n and j < m and expected[i] != ANY_LINES and line_matches(expected[i], actual[j]) and \
                cost[i + 1][j + 1] == c:
            shown.append(actual[j])
            i += 1
            j += 1
        elif i < n and cost[i + 1][j] + 1 == c:
            shown.append(expected[i])
            i += 1
        else:
            j += 1
    return False, shown


def make_workdir(root, parent):
    work = Path(tempfile.mkdtemp(prefix="doc-example-", dir=parent))
    for name in LINKED_FOLDERS:
        if (root / name).is_dir():
            (work / name).symlink_to(root / name, target_is_directory=True)
    return work


def run_block(block, root, env, parent):
    """Runs the block; returns a list of failure messages (empty when it passed)."""
    failures = []
    work = make_workdir(root, parent)
    for cmd in block.commands:
        to_run = strip_comment(cmd.text)
        try:
            proc = subprocess.run(["bash", "-o", "pipefail", "-c", to_run], cwd=work, env=env,
                                  stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  timeout=COMMAND_TIMEOUT_S)
            out = proc.stdout.decode("utf-8", errors="replace")
            status = proc.returncode
        except subprocess.TimeoutExpired as e:
            out = (e.stdout or b"").decode("utf-8", errors="replace")
            out += f"\n[doc_examples_test: timed out after {COMMAND_TIMEOUT_S} s]"
            status = None
        actual = out.split("\n")
        if actual and actual[-1] == "":
            actual.pop()
        ok, shown = compare(cmd.expected, actual)
        if ok:
            continue
        diff = difflib.unified_diff(shown, [a.rstrip() for a in actual],
                                    f"{block.path}:{cmd.line_no + 1} (expected, in the block at line {block.line_no})",
                                    f"actual output (exit status {status})", lineterm="", n=3)
        failures.append(f"{block.path}:{cmd.line_no}: $ {cmd.text}\n" + "\n".join(diff))
    return failures


def plural(n, word):
    return f"{n} {word}" + ("" if n == 1 else "s")


def main():
    here = Path(__file__).resolve()
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--tracer", required=True, help="the tracer executable the examples run as `tracer`")
    ap.add_argument("--root", default=str(here.parents[2]), help="the repository (default: this script's)")
    ap.add_argument("--only", action="append", default=[], metavar="FILE[:LINE]",
                    help="run only the blocks of FILE (relative to the root), or the one opening at LINE")
    args = ap.parse_args()

    root = Path(args.root).resolve()
    tracer = Path(args.tracer).resolve()
    if not tracer.is_file() or not os.access(tracer, os.X_OK):
        print(f"doc_examples_test: --tracer {args.tracer}: not an executable file", file=sys.stderr)
        return 2
    pages = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    pages = [p for p in pages if p.is_file()]
    if not pages:
        print(f"doc_examples_test: no README.md or docs/*.md under {root}", file=sys.stderr)
        return 2

    blocks = []
    for page in pages:
        blocks += parse_blocks(page, page.relative_to(root).as_posix())
    if args.only:
        def wanted(b):
            return any(o == b.path or o == b.where() for o in args.only)
        blocks = [b for b in blocks if wanted(b)]

    with tempfile.TemporaryDirectory(prefix="doc-examples-") as tmp:
        tmp = Path(tmp)
        bin_dir = tracer.parent
        if tracer.name != "tracer":  # e.g. a renamed build: give it the name the examples use
            bin_dir = tmp / "bin"
            bin_dir.mkdir()
            (bin_dir / "tracer").symlink_to(tracer)
        env = dict(os.environ)
        env["PATH"] = str(bin_dir) + os.pathsep + env.get("PATH", "")

        passed = failed = commands = 0
        skipped = []
        t0 = time.monotonic()
        for block in blocks:
            if block.problem:
                failed += 1
                print(f"FAIL {block.where()}: {block.problem}")
                continue
            if block.skip_reason:
                skipped.append(block)
                print(f"skip {block.where()}: not run: {block.skip_reason}")
                continue
            t = time.monotonic()
            failures = run_block(block, root, env, tmp)
            commands += len(block.commands)
            took = time.monotonic() - t
            if failures:
                failed += 1
                print(f"FAIL {block.where()} ({plural(len(block.commands), 'command')}, {took:.2f} s)")
                for f in failures:
                    print(f)
            else:
                passed += 1
                print(f"ok   {block.where()} ({plural(len(block.commands), 'command')}, {took:.2f} s)")
        print(f"{plural(len(blocks), 'block')}, {plural(commands, 'command')} run, "
              f"{plural(len(skipped), 'block')} not run, {time.monotonic() - t0:.1f} s")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
