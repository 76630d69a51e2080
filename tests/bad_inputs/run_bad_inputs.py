#!/usr/bin/env python3
"""The bad-input table test: every line of cases.txt is one hostile input.

A line is   STATUS | WORDS | ARGUMENTS
  STATUS     the expected exit status (2 for bad input)
  WORDS      comma-separated words the one-line message must contain (any case; may be
             empty); for STATUS 0 (a result, not an error) words of the standard output
  ARGUMENTS  the catchopt command line, split as a shell would; placeholders
             {files} (tests/bad_inputs/files), {tmp} (a scratch folder with the
             fixtures below), {source} (the source tree). A last argument
             ">FILE" sends the standard output to FILE (e.g. >/dev/full).

Each case runs with a time limit and (outside sanitizer builds) a memory
limit. It fails on a crash (a signal), a hang, a wrong status, an empty or
second line on stderr, or a missing word; and the fixtures a case could
clobber through a planted symbolic link must be unchanged afterwards.

usage: run_bad_inputs.py CATCHOPT CASES_FILE [--no-memory-limit]
"""
import os
import resource
import shlex
import subprocess
import sys
import tempfile

TIME_LIMIT_S = 20
MEMORY_LIMIT_BYTES = 1 << 30
VICTIM_TEXT = "victim: must not be overwritten\n"


def make_fixtures(tmp):
    """Output paths a hostile user could plant: symbolic links, a file where a folder is expected."""
    with open(os.path.join(tmp, "victim.csv"), "w") as f:
        f.write(VICTIM_TEXT)
    os.symlink(os.path.join(tmp, "victim.csv"), os.path.join(tmp, "link.csv"))
    os.mkdir(os.path.join(tmp, "victim_folder"))
    os.symlink(os.path.join(tmp, "victim_folder"), os.path.join(tmp, "link_folder"))
    with open(os.path.join(tmp, "afile"), "w") as f:
        f.write("a file, not a folder\n")
    os.mkdir(os.path.join(tmp, "afolder"))
    # Inputs too large to keep as files: past the 16 MiB input cap, nested
    # 20,000 deep, a 1 MB value.
    generated = {
        "big.yaml": "# " + "x" * (17 << 20) + "\n",
        "deep_flow.yaml": "problem: " + "[" * 20000 + "]" * 20000 + "\n",
        "deep_map.yaml": "a: " + "{b: " * 20000 + "1" + "}" * 20000 + "\n",
        "long_value.yaml": "robot: irb120\nproblem:\n  N: " + "9" * (1 << 20) + "\n",
        "long_key.yaml": "robot: irb120\n" + "k" * (1 << 20) + ": 1\n",
        "deep.urdf": '<robot name="deep">' + "<a>" * 20000 + "</a>" * 20000 + "</robot>\n",
        "many_joints.urdf": many_joints_urdf(300),
    }
    for name, text in generated.items():
        with open(os.path.join(tmp, name), "w") as f:
            f.write(text)


def many_joints_urdf(count):
    inertial = ('<inertial><mass value="1"/>'
                '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>')
    links = "".join(f'<link name="l{i}">{inertial}</link>' for i in range(count + 1))
    joints = "".join(f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
                     '<axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>'
                     for i in range(count))
    return f'<robot name="many">{links}{joints}</robot>\n'


def check_fixtures(tmp):
    with open(os.path.join(tmp, "victim.csv")) as f:
        if f.read() != VICTIM_TEXT:
            return "the file behind a planted symbolic link was overwritten"
    if os.listdir(os.path.join(tmp, "victim_folder")):
        return "a file was written into the folder behind a planted symbolic link"
    return None


def limits(memory_limit):
    def apply():
        if memory_limit:
            resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_BYTES, MEMORY_LIMIT_BYTES))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def run_case(program, line_number, line, places, memory_limit):
    status_text, words_text, arguments_text = (part.strip() for part in line.split("|", 2))
    expected = int(status_text)
    words = [w.strip() for w in words_text.split(",") if w.strip()]
    arguments = [a.format(**places) for a in shlex.split(arguments_text)]
    stdout_path = None
    if arguments and arguments[-1].startswith(">"):
        stdout_path = arguments.pop()[1:]
    stdout = open(stdout_path, "w") if stdout_path else subprocess.PIPE
    try:
        done = subprocess.run([program] + arguments, stdout=stdout, stderr=subprocess.PIPE, cwd=places["tmp"],
                              timeout=TIME_LIMIT_S, preexec_fn=limits(memory_limit))
    except subprocess.TimeoutExpired:
        return f"line {line_number}: hung (no exit within {TIME_LIMIT_S} s): {arguments_text}"
    finally:
        if stdout_path:
            stdout.close()
    stderr = done.stderr.decode("utf-8", "replace")
    # Status 0: a result, not an error; its words are in the output.
    searched = done.stdout.decode("utf-8", "replace") if expected == 0 and done.stdout else stderr
    problems = []
    if done.returncode < 0:
        problems.append(f"crashed with signal {-done.returncode}")
    elif done.returncode != expected:
        problems.append(f"exit status {done.returncode}, expected {expected}")
    lines = stderr.split("\n")
    if expected != 0 and (len(lines) != 2 or lines[1] != "" or not lines[0].strip()):
        problems.append(f"stderr is {len(lines) - 1} lines, expected exactly one")
    for word in words:
        if word.lower() not in searched.lower():
            problems.append(f"message lacks '{word}'")
    if len(stderr) > 1000:
        problems.append(f"message is {len(stderr)} bytes long")
    fixture_problem = check_fixtures(places["tmp"])
    if fixture_problem:
        problems.append(fixture_problem)
    if not problems:
        return None
    return f"line {line_number}: {arguments_text}: " + "; ".join(problems) + f"\n    stderr: {stderr[:300]!r}"


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    program, cases_path = os.path.abspath(sys.argv[1]), sys.argv[2]
    memory_limit = "--no-memory-limit" not in sys.argv[3:]
    here = os.path.dirname(os.path.abspath(cases_path))
    failures, count = [], 0
    with tempfile.TemporaryDirectory(prefix="catchopt-bad-inputs-") as tmp:
        make_fixtures(tmp)
        places = {"files": os.path.join(here, "files"), "tmp": tmp,
                  "source": os.path.abspath(os.path.join(here, "..", ".."))}
        with open(cases_path) as cases:
            for line_number, line in enumerate(cases, 1):
                if not line.strip() or line.lstrip().startswith("#"):
                    continue
                count += 1
                failure = run_case(program, line_number, line.rstrip("\n"), places, memory_limit)
                if failure:
                    failures.append(failure)
    for failure in failures:
        print(failure)
    print(f"{count} bad-input cases, {count - len(failures)} passed, {len(failures)} failed")
    return 1 if failures or count == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
