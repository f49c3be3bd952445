# sotool script as a user runs it: the script's arguments, its output, a script that raises, its
# exit status, --trust (docs/aglib.md, docs/sotool.md).
from conftest import OBJECTS, sotool


def write(folder, name, text):
    path = folder / name
    path.write_text(text)
    return path


def test_cmdline_returns_the_arguments_after_the_script_options_too(tmp_path):
    write(tmp_path, "args.py", "import sys\nfrom aglib import *\nprint(repr(cmdline()))\nprint(sys.argv[1:])\n")
    status, out, err = sotool("script", "args.py", "a", "--trust", "-x", "b c", cwd=tmp_path)
    assert (status, err) == (0, "")
    assert out == "'a --trust -x b c'\n['a', '--trust', '-x', 'b c']\n"
    assert sotool("script", "args.py", cwd=tmp_path)[1] == "''\n[]\n"


def test_a_script_that_raises_exits_1_with_the_traceback(tmp_path):
    write(tmp_path, "bad.py", "from aglib import *\nvh = vhnew('bob', 'SOLID')\nprint('made', vh)\nvhwalk(7, 0, 0)\n")
    status, out, err = sotool("script", "bad.py", cwd=tmp_path)
    assert (status, out) == (1, "made 0\n")
    assert err == ('Traceback (most recent call last):\n'
                   '  File "bad.py", line 4, in <module>\n'
                   '    vhwalk(7, 0, 0)\n'
                   'ValueError: vhwalk: vh 7 does not exist (the ids are 0 to 0)\n')
    write(tmp_path, "syntax.py", "from aglib import *\nvhnew(\n")
    status, out, err = sotool("script", "syntax.py", cwd=tmp_path)
    assert status == 1 and "SyntaxError" in err


def test_sys_exit_gives_the_exit_status(tmp_path):
    write(tmp_path, "three.py", "import sys\nsys.exit(3)\n")
    write(tmp_path, "none.py", "import sys\nprint('bye')\nsys.exit()\n")
    write(tmp_path, "text.py", "import sys\nsys.exit('no door here')\n")
    assert sotool("script", "three.py", cwd=tmp_path)[0] == 3
    assert sotool("script", "none.py", cwd=tmp_path) == (0, "bye\n", "")
    assert sotool("script", "text.py", cwd=tmp_path) == (1, "", "no door here\n")


def test_unusable_calls_exit_2(tmp_path):
    for arguments in [("script",), ("script", "nothing.py"), ("script", "--frames", "3", "x.py")]:
        status, out, err = sotool(*arguments, cwd=tmp_path)
        assert (status, out) == (2, ""), arguments
        assert err.startswith("sotool: ") and "(sotool script --help lists its arguments and options)" in err
    assert sotool("script", "nothing.py", cwd=tmp_path)[2].startswith(
        "sotool: script: cannot read nothing.py: there is no such file\n")


def test_trust_lets_pythonfunc_run(tmp_path):
    script = write(tmp_path, "greet.py", f"from aglib import *\nsopath({str(OBJECTS)!r})\n"
                                         "so = sonew('greeter', 'python.so')\nsoexec(so)\nsowait(so)\n")
    assert sotool("script", script, cwd=tmp_path) == (
        0, "", "sotool: greeter: PythonFunc 'print('hello')' skipped: the file is not trusted\n")
    assert sotool("script", "--trust", script, cwd=tmp_path) == (0, "hello\n", "")


def test_the_scripts_folder_is_searched_for_objects_and_modules(tmp_path):
    (tmp_path / "lib.py").write_text("def name():\n    return 'signal'\n")
    (tmp_path / "signal.so").write_bytes((OBJECTS / "signal.so").read_bytes())
    write(tmp_path, "main.py", "from aglib import *\nimport lib\nprint(voname(sonew(lib.name(), 'signal.so')))\n")
    assert sotool("script", tmp_path / "main.py") == (0, "signal\n", "")
