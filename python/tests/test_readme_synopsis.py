# Tests that the README's synopses of the command line are castor's: every subcommand that
# `castor --help` lists has a synopsis line in the README ("castor SUB" then a placeholder or an
# option), and the options those lines give are exactly those `castor SUB --help` lists.
import re
import subprocess

from conftest import SOURCE_DIR

OPTION = re.compile(r"(?<![\w-])(--[a-z][a-z-]*|-[a-z])\b")


def readme_synopses():
    """{subcommand: options} from the README's indented code lines that are synopses."""
    lines = (SOURCE_DIR / "README.md").read_text().splitlines()
    found = {}
    current = None
    for line in lines:
        m = re.match(r"^    castor (\w+)(?:\s+(.*))?$", line)
        if m:
            rest = m.group(2) or ""
            first = rest.split()[0] if rest.split() else ""
            synopsis = not rest or first.startswith("[") or first.startswith("--") or re.match(r"^[A-Z][A-Z_.]*$", first)
            current = m.group(1) if synopsis else None
            if current:
                found.setdefault(current, set()).update(OPTION.findall(rest.split("#")[0]))
        elif current and re.match(r"^ {8,}\[", line):  # a synopsis's continuation line
            found[current].update(OPTION.findall(line))
        else:
            current = None
    return found


def help_options(castor_exe, sub):
    out = subprocess.run([str(castor_exe), sub, "--help"], capture_output=True, text=True, check=True).stdout
    options = set()
    in_options = False
    for line in out.splitlines():
        if line.startswith("Options:"):
            in_options = True
            continue
        if in_options and not line.strip():
            break
        if in_options:
            m = re.match(r"^\s+((?:-[a-z],)?--[a-z-]+)", line)
            if m:
                names = m.group(1).split(",")
                options.add(tuple(names))
    return options


def subcommands(castor_exe):
    out = subprocess.run([str(castor_exe), "--help"], capture_output=True, text=True, check=True).stdout
    block = out.split("Subcommands:")[1].split("\n\n")[0]
    return [line.split()[0] for line in block.splitlines() if line.strip()]


def test_readme_synopses_match_castor_help(castor_exe):
    readme = readme_synopses()
    subs = subcommands(castor_exe)
    assert {"run", "view", "scenes", "validate", "sweep", "render", "check", "trim", "ablation"} <= set(subs)
    for sub in subs:
        assert sub in readme, f"README.md has no synopsis line for castor {sub}"
        documented = readme[sub]
        for names in help_options(castor_exe, sub):
            if "--help" in names:
                continue
            assert any(n in documented for n in names), f"castor {sub}: README's synopsis lacks {'/'.join(names)}"
        known = {n for names in help_options(castor_exe, sub) for n in names}
        for option in documented:
            assert option in known, f"castor {sub}: README's synopsis gives {option}, which castor {sub} --help does not list"


def test_subcommand_help_does_not_repeat_the_exit_status_list(castor_exe):
    whole = subprocess.run([str(castor_exe), "--help"], capture_output=True, text=True, check=True).stdout
    assert "130 interrupted" in whole and "Examples:" in whole
    for sub in subcommands(castor_exe):
        text = subprocess.run([str(castor_exe), sub, "--help"], capture_output=True, text=True, check=True).stdout
        assert "Examples:" not in text and "castor check: 0 consistent" not in text, sub
        assert text.count("Exit status") == 1, sub
