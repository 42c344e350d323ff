"""Fields for ParaView, written with VTK's Python package (Debian: python3-vtk9).

- fields.vtr: the r-z grid as a vtkRectilinearGrid, one cell per coarse-graining cell, x = r,
  y = 0 (one layer), z = z; every column of fields.csv is a cell array, the velocity also as the
  vector (v_r, v_psi, v_z).
- fields_3d.vts (optional): the same cells revolved over the angular range as a
  vtkStructuredGrid, with the velocity as a Cartesian vector at each cell's angle.
"""
import numpy as np


def _vtk():
    try:
        import vtk
        from vtk.util import numpy_support
    except ImportError:
        raise SystemExit("postproc: VTK output needs VTK's Python package: apt-get install python3-vtk9")
    return vtk, numpy_support


def _cell_arrays(fields, shape):
    """{name: array (nr, nz)} of the fields' columns on the grid (fields are sorted by r, then z)."""
    table = fields.sort_values(["r", "z"])
    return {c: table[c].to_numpy(dtype=float).reshape(shape) for c in table.columns if c not in ("r", "z")}


def _add(vtk_data, numpy_support, name, values):
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values), deep=True)
    array.SetName(name)
    vtk_data.GetCellData().AddArray(array)


def _write(writer, data, path):
    writer.SetFileName(path)
    writer.SetInputData(data)
    if not writer.Write():
        raise SystemExit("postproc: could not write {}".format(path))


def write_rz(fields, grid, path):
    """fields (the DataFrame of CoarseGrainer.fields) on grid (postproc.grid.Grid) -> path (.vtr)."""
    vtk, ns = _vtk()
    nr, nz = grid.shape
    out = vtk.vtkRectilinearGrid()
    out.SetDimensions(nr + 1, 1, nz + 1)
    out.SetXCoordinates(ns.numpy_to_vtk(np.asarray(grid.r_edges, dtype=float), deep=True))
    out.SetYCoordinates(ns.numpy_to_vtk(np.zeros(1), deep=True))
    out.SetZCoordinates(ns.numpy_to_vtk(np.asarray(grid.z_edges, dtype=float), deep=True))
    arrays = _cell_arrays(fields, (nr, nz))
    # VTK orders cells with x (r) fastest: (nz, nr) flattened
    for name, values in arrays.items():
        _add(out, ns, name, values.T.ravel())
    velocity = np.column_stack([arrays[c].T.ravel() for c in ("v_r", "v_psi", "v_z")])
    _add(out, ns, "velocity_cylindrical", velocity)
    _write(vtk.vtkXMLRectilinearGridWriter(), out, path)


def write_revolved(fields, grid, psi_range, path, segments=None):
    """The r-z cells revolved over psi_range (radians; None: the full ring) -> path (.vts)."""
    vtk, ns = _vtk()
    start, end = psi_range if psi_range is not None else (0.0, 2 * np.pi)
    nr, nz = grid.shape
    n_psi = segments or max(8, int(np.ceil(np.degrees(end - start) / 5.0)))  # 5 degrees a cell
    psi_edges = np.linspace(start, end, n_psi + 1)
    # points: x (r) fastest, then y (psi), then z
    R, P, Z = np.meshgrid(grid.r_edges, psi_edges, grid.z_edges, indexing="ij")
    points = np.column_stack([(R * np.cos(P)).ravel(order="F"), (R * np.sin(P)).ravel(order="F"),
                              Z.ravel(order="F")])
    out = vtk.vtkStructuredGrid()
    out.SetDimensions(nr + 1, n_psi + 1, nz + 1)
    vtk_points = vtk.vtkPoints()
    vtk_points.SetData(ns.numpy_to_vtk(points, deep=True))
    out.SetPoints(vtk_points)
    arrays = _cell_arrays(fields, (nr, nz))
    def revolve(values):  # (nr, nz) -> cells (nr, n_psi, nz) flattened with r fastest
        return np.repeat(values[:, None, :], n_psi, axis=1).ravel(order="F")
    for name, values in arrays.items():
        _add(out, ns, name, revolve(values))
    psi_mid = 0.5 * (psi_edges[1:] + psi_edges[:-1])
    c, s = np.cos(psi_mid)[None, :, None], np.sin(psi_mid)[None, :, None]
    vr, vp, vz = (np.repeat(arrays[k][:, None, :], n_psi, axis=1) for k in ("v_r", "v_psi", "v_z"))
    velocity = np.column_stack([(vr * c - vp * s).ravel(order="F"), (vr * s + vp * c).ravel(order="F"),
                                vz.ravel(order="F")])
    _add(out, ns, "velocity", velocity)
    _write(vtk.vtkXMLStructuredGridWriter(), out, path)
