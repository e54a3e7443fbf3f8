"""quern_plot.vtk_frames: the contacts/ frames by time, and their nodes with point data, whether
the appended data is plain, zlib-compressed (what ParaView writes by default) or LZMA-compressed
(what `quern run` writes)."""

import os

import numpy as np
import pytest

import synthetic
from quern_plot.vtk_frames import frames, read_pieces, read_pieces_raw


@pytest.mark.parametrize("compress", [None, "zlib", "lzma"])
def test_pieces_are_read_back_plain_or_compressed(tmp_path, compress):
    upper = np.array([[1.0, 2, 3], [4, 5, 6], [7, 8, 9]])
    lower = np.array([[-1.0, -2, -3.5]])
    path = str(tmp_path / "frame_00000.vtp")
    synthetic.write_vtp_frame(path, [(upper, [3, 3, 4]), (lower, [5])], jaws=[0, 1], compress=compress)
    pieces = read_pieces_raw(path, ("region_id", "jaw"))
    assert len(pieces) == 2
    assert np.array_equal(pieces[0]["points"], upper) and np.array_equal(pieces[1]["points"], lower)
    assert list(pieces[0]["region_id"]) == [3, 3, 4] and list(pieces[1]["jaw"]) == [1]
    with pytest.raises(ValueError, match="point data nothing"):
        read_pieces_raw(path, ("nothing",))


def test_frames_are_listed_by_their_time_in_the_pvd(tmp_path):
    contacts = tmp_path / "contacts"
    contacts.mkdir()
    for name in ("frame_00000.vtp", "frame_00001.vtp"):
        (contacts / name).write_bytes(b"")
    (contacts / "contacts.pvd").write_text(
        '<?xml version="1.0"?>\n<VTKFile type="Collection"><Collection>\n'
        '<DataSet timestep="0.2" file="frame_00001.vtp"/>\n<DataSet timestep="0" file="frame_00000.vtp"/>\n'
        '</Collection></VTKFile>\n')
    assert frames(str(contacts)) == [(0.0, str(contacts / "frame_00000.vtp")),
                                     (0.2, str(contacts / "frame_00001.vtp"))]
    os.remove(contacts / "contacts.pvd")
    listed = frames(str(contacts))
    assert [p for _, p in listed] == [str(contacts / "frame_00000.vtp"), str(contacts / "frame_00001.vtp")]
    assert frames(str(tmp_path / "nowhere")) == []


def test_a_file_this_reader_cannot_parse_goes_to_vtk_or_is_one_error(tmp_path):
    path = tmp_path / "frame_00000.vtp"
    path.write_text('<?xml version="1.0"?>\n<VTKFile type="PolyData"><PolyData></PolyData></VTKFile>\n')
    with pytest.raises(ValueError):
        read_pieces(str(path))
