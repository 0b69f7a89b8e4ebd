"""A mistyped vehicle name gets a did-you-mean and exit code 2, never a traceback."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app
from hoverlta.model.catalogue import bundled_names, suggest_bundled
from hoverlta.model.errors import VehicleError
from hoverlta.model.loader import load_vehicle

runner = CliRunner()


@pytest.mark.parametrize(
    ("typed", "meant"),
    [("quadrotr", "quadrotor"), ("Quadrotor", "quadrotor"), ("TRIROTOR", "trirotor"),
     ("birotr", "birotor"), ("trirotor.toml", "trirotor"), ("Birotor.TOML", "birotor"),
     ("quadrorotor", "quadrotor"), ("trirotr", "trirotor")],
)  # fmt: skip
def test_cli_suggests_the_bundled_vehicle(typed, meant):
    for args in (["analyze", typed], ["mass", typed, "--format", "json"],
                 ["vehicles", "export", typed]):  # fmt: skip
        r = runner.invoke(app, args, env={"COLUMNS": "200"})
        assert r.exit_code == 2, (args, r.output)
        assert f"did you mean '{meant}'?" in r.stderr, (args, r.stderr)
        assert "Traceback" not in r.output
        assert r.stdout == ""


@pytest.mark.parametrize("typed", ["xyz", "nosuch.toml", "./quadrotr", "dir/trirotor.toml", "tri"])
def test_no_suggestion_for_a_path_or_an_unlike_name(typed):
    assert suggest_bundled(typed) is None
    r = runner.invoke(app, ["analyze", typed], env={"COLUMNS": "200"})
    assert r.exit_code == 2
    assert "did you mean" not in r.stderr and "no such file" in r.stderr


def test_suggestion_is_always_a_bundled_name_and_the_exact_name_loads(rng):
    letters = "abcdefghijklmnopqrstuvwxyz"
    for name in bundled_names():
        assert suggest_bundled(name) == name
        load_vehicle(name)  # the exact name still loads
        for _ in range(30):  # one random edit of a bundled name is recognised
            chars = list(name)
            i = int(rng.integers(len(chars)))
            edit = int(rng.integers(3))
            if edit == 0:
                del chars[i]
            elif edit == 1:
                chars[i] = letters[int(rng.integers(26))]
            else:
                chars.insert(i, letters[int(rng.integers(26))])
            typo = "".join(chars)
            guess = suggest_bundled(typo)
            assert guess in bundled_names(), typo
            if typo not in bundled_names():
                with pytest.raises(VehicleError, match="did you mean"):
                    load_vehicle(typo)


def test_catalogue_agrees_with_the_validated_vehicles():
    """``hoverlta vehicles`` lists from the TOML alone; the full load gives the same."""
    from hoverlta.model.catalogue import bundled_catalogue

    for item in bundled_catalogue():
        v = load_vehicle(item["name"])
        assert item == {"name": v.name, "rotors": len(v.rotors), "description": v.description}
