"""Python codelets: manifest, registration, use by type from YAML, errors."""
import textwrap

import numpy as np
import pytest

import mindgraph as mg


class Scaler(mg.Codelet):
    manifest = mg.Manifest("py_test.scaler", "scales the drive",
                           inputs={"x": "double"}, outputs={"y": ("double", "x times factor")},
                           params={"factor": (2.0, "the scale"), "tag": "t"})

    def setup(self):
        self.calls = 0

    def proc(self):
        self.calls += 1
        self.write("y", self.params["factor"] * self.read("x"))


class Bad(mg.Codelet):
    manifest = mg.Manifest("py_test.bad", "raises", inputs={"x": "double"},
                           outputs={"y": "double"})

    def proc(self):
        raise RuntimeError("bad codelet " + str(self.cycle))


class WrongWrite(mg.Codelet):
    manifest = mg.Manifest("py_test.wrong_write", "writes a string to a double",
                           inputs={"x": "double"}, outputs={"y": "double"})

    def proc(self):
        self.write("y", "text")


mg.register_codelet(Scaler)
mg.register_codelet(Bad)
mg.register_codelet(WrongWrite)


def _arch(tmp_path, repo, codelet_type, params=""):
    f = tmp_path / "with_py.yaml"
    f.write_text(textwrap.dedent(f"""\
        extends: {repo}/architectures/experiments/exp06.yaml
        name: PY
        memories:
          scaled: double
        codelets:
          scaler:
            type: {codelet_type}
            group: drive
            {params}
            inputs: {{x: drive}}
            outputs: {{y: scaled}}
        """))
    return mg.load(str(f))


def test_registered_type_runs_from_yaml(tmp_path, repo):
    assert "py_test.scaler" in mg.codelet_types()
    mind = _arch(tmp_path, repo, "py_test.scaler", "params: {factor: 3}").build(seed=1)
    assert "scaler" in mind.codelets
    for _ in range(5):
        mind.step()
        assert mind["scaled"] == 3 * mind["drive"]


def test_params_are_checked_against_the_manifest(tmp_path, repo):
    with pytest.raises(mg.InputError, match="factr"):
        _arch(tmp_path, repo, "py_test.scaler", "params: {factr: 3}")
    with pytest.raises(mg.InputError, match="py_test.scalr"):
        _arch(tmp_path, repo, "py_test.scalr")


def test_duplicate_registration_is_refused():
    with pytest.raises(ValueError, match="py_test.scaler"):
        mg.register_codelet(Scaler)


def test_bad_manifest():
    class NoManifest(mg.Codelet):
        pass

    with pytest.raises(TypeError):
        mg.register_codelet(NoManifest)

    class BadType(mg.Codelet):
        manifest = mg.Manifest("py_test.badtype", "", inputs={"x": "doubel"})

    with pytest.raises(ValueError, match="did you mean 'double'"):
        mg.register_codelet(BadType)


def test_exception_names_the_codelet(tmp_path, repo):
    mind = _arch(tmp_path, repo, "py_test.bad").build(seed=1)
    with pytest.raises(Exception, match="scaler") as e:
        mind.step()
    assert "bad codelet" in str(e.value) or "bad codelet" in repr(e.value.__cause__)


def test_wrong_write_is_a_type_error(tmp_path, repo):
    mind = _arch(tmp_path, repo, "py_test.wrong_write").build(seed=1)
    with pytest.raises(Exception, match="expected a number"):
        mind.step()


def test_python_codelet_in_an_experiment(tmp_path, repo):
    arch = _arch(tmp_path, repo, "py_test.scaler")
    s = mg.Experiment(arch, seed=2).run(episodes=20, test_episodes=1, out=str(tmp_path / "o"))
    assert s["completed"]
