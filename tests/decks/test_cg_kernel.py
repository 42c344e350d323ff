"""The compiled coarse-graining kernel (postproc/kernel/cg_kernel.cpp) against the numpy path,
Lucy's kernel, the ParaView files, the time-resolved windows and the printed numbers."""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from scipy import integrate

import run_cases  # noqa: F401  (puts the repository on sys.path)
from postproc import cli, fields, grid, kernel, report
from test_postproc import GEOMETRY, RHO, grains, run_cli, write_run

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def contacts(n, seed):
    """Pair contacts as in.splitbottom dumps them (16 columns), branches of about a diameter."""
    rng = np.random.default_rng(seed)
    r = np.sqrt(rng.uniform(GEOMETRY["R_i"] ** 2, GEOMETRY["R_o"] ** 2, n))
    psi = rng.uniform(0, 2 * np.pi, n)
    x2 = np.column_stack([r * np.cos(psi), r * np.sin(psi), rng.uniform(0, GEOMETRY["H"], n)])
    x1 = x2 + rng.normal(0, 1.2e-3, (n, 3))
    force = rng.normal(0, 1e-3, (n, 3))
    table = np.zeros((n, 16))
    table[:, 0:3], table[:, 3:6], table[:, 9:12] = x1, x2, force
    table[:, 6], table[:, 7] = np.arange(n), np.arange(n) + 1
    table[:, 13:16] = 0.5 * (x1 + x2)
    return table


def sums(kernel_name, backend, psi_range, frame, pair, wall, width=1.2e-3):
    g = grid.Grid(GEOMETRY["R_i"], GEOMETRY["R_o"], 1.5 * GEOMETRY["H"], 2.5e-3, 2.5e-3, kernel=kernel_name,
                  width=width, backend=backend)
    assert g.backend == backend
    cg = fields.CoarseGrainer(g, psi_range)
    cg.add_particles(frame)
    cg.add_pair_contacts(pair)
    cg.add_wall_contacts(wall)
    return cg


def assert_same(a, b, rtol=1e-12):
    """Equal to rtol relative to each quantity's largest magnitude on the grid (sums of many
    terms in another order differ by round-off of the largest, not of each cell)."""
    for k in range(a.shape[-1]):
        scale = np.max(np.abs(a[..., k]))
        assert np.max(np.abs(a[..., k] - b[..., k])) <= rtol * scale, "quantity {}".format(k)


def test_compiled_kernel_is_built():
    assert kernel.load() is not None, "build/postproc/_cg_kernel*.so missing: bash scripts/setup.sh"


@pytest.mark.parametrize("psi_range", [None, (0.3, 1.9)])
@pytest.mark.parametrize("kernel_name", ["bins", "gauss", "lucy"])
def test_compiled_and_numpy_paths_agree(kernel_name, psi_range):
    frame = grains(20000, 3, lambda x, y, z: (-0.7 * y + 1e-3 * z, 0.7 * x, 0.01 * x))
    pair = pd.DataFrame(contacts(30000, 4)).set_axis(
        ["x1", "y1", "z1", "x2", "y2", "z2", "id1", "id2", "periodic", "fx", "fy", "fz", "delta", "cx", "cy", "cz"],
        axis=1)
    wall = pair.rename(columns={"x1": "x", "y1": "y", "z1": "z"})[["cx", "cy", "cz", "x", "y", "z", "fx", "fy", "fz"]]
    numpy_cg = sums(kernel_name, "numpy", psi_range, frame, pair, wall)
    compiled_cg = sums(kernel_name, "compiled", psi_range, frame, pair, wall)
    assert_same(numpy_cg.particle_sums, compiled_cg.particle_sums)
    assert_same(numpy_cg.contact_sums, compiled_cg.contact_sums)
    assert compiled_cg.mass_in_range == pytest.approx(numpy_cg.mass_in_range, rel=1e-12)
    a = numpy_cg.fields(RHO, 2e-3, 3)
    b = compiled_cg.fields(RHO, 2e-3, 3)
    for column in ("density", "omega", "p", "tau", "sigma_rz"):
        np.testing.assert_allclose(b[column], a[column], rtol=1e-9, atol=1e-12 * np.nanmax(np.abs(a[column])))


def test_generic_deposit_agrees_and_points_far_off_the_grid_add_nothing():
    rng = np.random.default_rng(9)
    r = np.concatenate([rng.uniform(0.0, 0.06, 5000), [1e9, -1e9, np.nan]])
    z = np.concatenate([rng.uniform(-0.01, 0.04, 5000), [0.01, 0.01, 0.01]])
    for kernel_name in ("bins", "gauss", "lucy"):
        for k in (1, 3, 6, 13, 20):
            values = rng.normal(size=(len(r), k))
            values[-3:] = 1.0
            out = [grid.Grid(GEOMETRY["R_i"], GEOMETRY["R_o"], 1.5 * GEOMETRY["H"], 2.5e-3, 2.5e-3,
                             kernel=kernel_name, backend=b).deposit(r, z, values) for b in ("numpy", "compiled")]
            assert_same(out[0], out[1])


def test_lucy_kernel_integrates_to_one_and_has_the_width_as_standard_deviation():
    width = 1.3e-3
    cutoff = grid.LUCY_CUTOFF_PER_WIDTH * width
    norm, _ = integrate.quad(lambda d: float(grid.lucy(d, cutoff)) * 2 * np.pi * d, 0, cutoff)
    assert norm == pytest.approx(1.0, rel=1e-10)
    # variance per coordinate: half the mean squared distance in the plane
    second, _ = integrate.quad(lambda d: float(grid.lucy(d, cutoff)) * 2 * np.pi * d ** 3, 0, cutoff)
    assert math.sqrt(0.5 * second) == pytest.approx(width, rel=1e-10)
    assert float(grid.lucy(cutoff, cutoff)) == 0.0 and float(grid.lucy(1.01 * cutoff, cutoff)) == 0.0
    g = grid.Grid(0.0, 0.05, 0.05, 1e-3, 1e-3, kernel="lucy", width=width)
    assert g.cutoff == pytest.approx(cutoff)


def test_bad_kernel_settings_are_refused():
    with pytest.raises(ValueError, match="kernel must be one of bins, gauss, lucy"):
        grid.Grid(0.01, 0.05, 0.05, 1e-3, 1e-3, kernel="box")
    with pytest.raises(ValueError, match="kernel width must be > 0"):
        grid.Grid(0.01, 0.05, 0.05, 1e-3, 1e-3, kernel="gauss", width=-1e-3)
    with pytest.raises(ValueError, match="spans more than 20 cells"):
        grid.Grid(0.01, 0.05, 0.05, 1e-4, 1e-4, kernel="gauss", width=1e-3)
    with pytest.raises(ValueError, match="below 1/50 of a cell"):
        grid.Grid(0.01, 0.05, 0.05, 1e-3, 1e-3, kernel="gauss", width=1e-5)
    with pytest.raises(ValueError, match="backend must be"):
        grid.Grid(0.01, 0.05, 0.05, 1e-3, 1e-3, backend="gpu")


def test_missing_build_falls_back_to_numpy_with_a_message_and_compiled_is_an_error(tmp_path):
    code = ("import sys; sys.path.insert(0, {root!r}); from postproc import grid\n"
            "print(grid.Grid(0.01, 0.05, 0.05, 1e-3, 1e-3).backend)\n"
            "grid.Grid(0.01, 0.05, 0.05, 1e-3, 1e-3, backend='compiled')\n").format(root=ROOT)
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=dict(os.environ, WETGRAN_BUILD=str(tmp_path)))
    assert run.stdout.strip() == "numpy"
    assert "compiled kernel not found in {}".format(tmp_path / "postproc") in run.stderr
    assert "the compiled coarse-graining kernel is not built" in run.stderr and run.returncode != 0


def _read_vtk(path):
    import vtk
    from vtk.util import numpy_support
    reader = (vtk.vtkXMLRectilinearGridReader if path.endswith(".vtr") else vtk.vtkXMLStructuredGridReader)()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    cells = data.GetCellData()
    arrays = {cells.GetArrayName(i): numpy_support.vtk_to_numpy(cells.GetArray(i))
              for i in range(cells.GetNumberOfArrays())}
    return data, arrays


def test_vtk_files_read_back_with_the_fields(tmp_path):
    omega = 0.5
    frames = [grains(8000, s, lambda x, y, z: (-omega * y, omega * x, 0 * z)) for s in (1, 2)]
    write_run(tmp_path / "run", frames)
    table, _ = run_cli(tmp_path / "run", tmp_path / "out", "--vtk-3d", "--kernel", "gauss")
    out = tmp_path / "out" / "run"
    data, arrays = _read_vtk(str(out / "fields.vtr"))
    nr, nz = table["r"].nunique(), table["z"].nunique()
    assert data.GetDimensions() == (nr + 1, 1, nz + 1) and data.GetNumberOfCells() == nr * nz
    ordered = table.sort_values(["z", "r"])  # VTK's cell order: r fastest
    for column in ("density", "omega", "p", "solid_fraction", "n_samples"):
        np.testing.assert_allclose(arrays[column], ordered[column].to_numpy(), rtol=1e-13)  # via fields.csv
    np.testing.assert_allclose(arrays["velocity_cylindrical"][:, 1], ordered["v_psi"].to_numpy(), rtol=1e-13)
    bounds = data.GetBounds()
    assert bounds[0] == pytest.approx(GEOMETRY["R_i"]) and bounds[5] == pytest.approx(1.5 * GEOMETRY["H"])
    data3, arrays3 = _read_vtk(str(out / "fields_3d.vts"))
    n_psi = data3.GetDimensions()[1] - 1
    assert data3.GetNumberOfCells() == nr * n_psi * nz and n_psi == 72  # the full ring, 5 degrees a cell
    assert np.nansum(arrays3["density"]) == pytest.approx(n_psi * np.nansum(table["density"]))
    # rigid rotation: the Cartesian velocity of each 3D cell has the magnitude of its r-z cell's
    # v_psi (VTK order: r fastest, then psi, then z)
    v_psi = ordered["v_psi"].to_numpy().reshape(nz, nr)
    expected = np.abs(np.repeat(v_psi[:, None, :], n_psi, axis=1)).ravel()
    np.testing.assert_allclose(np.linalg.norm(arrays3["velocity"], axis=1), expected, rtol=1e-12)
    assert np.nanmax(np.abs(arrays3["velocity"][:, 2])) < 1e-12


def test_every_gives_windows_that_add_up_to_the_whole(tmp_path):
    frames = [grains(6000, s, lambda x, y, z: (-0.3 * y, 0.3 * x, 0 * z)) for s in range(5)]
    write_run(tmp_path / "run", frames, window=(0.0, 1.0))
    table, _ = run_cli(tmp_path / "run", tmp_path / "out", "--every", "2")
    out = tmp_path / "out" / "run"
    windows = sorted(os.listdir(out / "time"))
    assert windows == ["fields_000.csv", "fields_001.csv", "fields_002.csv"]  # 2 + 2 + 1 snapshots
    evolution = pd.read_csv(out / "band_evolution.csv")
    assert set(evolution["n_snapshots"]) <= {1, 2} and 2 in set(evolution["n_snapshots"])
    assert (out / "band_evolution.png").stat().st_size > 10000
    # the whole window's density is the snapshot-weighted mean of the windows'
    parts = [pd.read_csv(out / "time" / w) for w in windows]
    weights = [2, 2, 1]
    mean = sum(w * p["density"].fillna(0) for w, p in zip(weights, parts)) / 5
    np.testing.assert_allclose(table["density"].fillna(0), mean, rtol=1e-12, atol=1e-9)
    with pytest.raises(SystemExit, match="--every must be 1 or more"):
        cli.main([str(tmp_path / "run"), "--out", str(tmp_path / "out2"), "--every", "0"])


@pytest.mark.parametrize("value,error,unit,scale,text", [
    (0.16130329722553094, 0.0041, "", 1.0, "0.1613 ± 0.0041"),
    (-2.0512925098524306, 1.2, "Pa", 1.0, "-2.1 ± 1.2 Pa"),
    (0.0357184, 3.78e-6, "", 1e-3, "35.7184 ± 0.0038"),
    (1234.5, 56.0, "", 1.0, "1234 ± 56"),
    (98765.0, 4321.0, "Pa", 1.0, "98800 ± 4300 Pa"),
    (0.123, 0.0196, "", 1.0, "0.123 ± 0.020"),
    (1.0, None, "", 1.0, "1 (no error)"),
    (1.6e-15, 2.1e-16, "", 1.0, "(1.60 ± 0.21)e-15"),
    (2.5e7, 3.1e5, "Pa", 1.0, "(2.500 ± 0.031)e7 Pa"),
    (0.0, 0.004, "", 1.0, "0.0000 ± 0.0040"),
    (None, 0.1, "", 1.0, "n/a"),
])
def test_numbers_are_printed_with_the_digits_their_error_allows(value, error, unit, scale, text):
    assert report.with_error(value, error, unit, scale) == text


def test_summary_md_has_the_headline_numbers(tmp_path):
    frames = []
    for seed in (1, 2):
        def velocity(x, y, z):  # the erf profile of eq. 11 about R_c = 30 mm, W = 4 mm
            r = np.hypot(x, y)
            w = 2 * np.pi * 0.1 * 0.5 * (1 + np.vectorize(math.erf)((r - 0.03) / 0.004))
            return -w * y, w * x, 0 * z
        frames.append(grains(30000, seed + 10, velocity))
    write_run(tmp_path / "run", frames)
    run_cli(tmp_path / "run", tmp_path / "out")
    text = (tmp_path / "out" / "run" / "summary.md").read_text()
    assert "| z [mm] | R_c [mm] | W [mm] |" in text and "±" in text and "mu_m" in text
    summary = json.load(open(tmp_path / "out" / "run" / "summary.json"))
    row = min(summary["shear_band"], key=lambda b: abs(b["z"] - 0.5 * GEOMETRY["H"]))  # nearest H/2
    assert report.with_error(row["R_c"], row["R_c_err"], scale=1e-3) in text
