import io
import stat
import tarfile
import zipfile

import pytest
import zstandard

from delta_core.errors import RecordingError
from delta_core.io.archive import ArchiveLimits, archive_kind, extract_archive, pack_folder
from delta_core.io.recording import open_recording

pytestmark = pytest.mark.unit


def make_zip(path, members, compression=zipfile.ZIP_DEFLATED):
    with zipfile.ZipFile(path, "w", compression) as zf:
        for name, data in members:
            if isinstance(data, zipfile.ZipInfo):
                zf.writestr(data, b"target")
            else:
                zf.writestr(name, data)
    return path


def make_tar(path, members, zstd=False):
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w") as tf:
        for info, data in members:
            tf.addfile(info, io.BytesIO(data) if data is not None else None)
    raw = buf.getvalue()
    path.write_bytes(zstandard.ZstdCompressor().compress(raw) if zstd else raw)
    return path


def file_info(name, size):
    info = tarfile.TarInfo(name)
    info.size = size
    return info


def link_info(name, kind):
    info = tarfile.TarInfo(name)
    info.type = kind
    info.linkname = "recording.json" if kind == tarfile.LNKTYPE else "/etc/passwd"
    return info


def assert_refused(archive, dest, match, limits=None):
    with pytest.raises(RecordingError, match=match):
        extract_archive(archive, dest, limits)
    assert list(dest.iterdir()) == []  # nothing left behind
    assert not list(archive.parent.rglob("escaped*")) and not list(
        archive.parent.parent.rglob("escaped*"))


def test_zip_with_dotdot_is_refused(tmp_path):
    z = make_zip(tmp_path / "a.zip", [("recording.json", b"{}"), ("../escaped.txt", b"x")])
    assert_refused(z, tmp_path / "out", r"a\.zip: member '\.\./escaped\.txt' leaves the "
                                        "recording")


@pytest.mark.parametrize("name", ["/escaped.txt", "frames/../../escaped.txt", "C:/escaped.txt",
                                  "frames\\..\\escaped.txt"])
def test_zip_with_absolute_or_windows_paths_is_refused(tmp_path, name):
    z = make_zip(tmp_path / "a.zip", [("recording.json", b"{}"), (name, b"x")])
    assert_refused(z, tmp_path / "out", "leaves the recording")


def test_zip_symlink_is_refused(tmp_path):
    info = zipfile.ZipInfo("frames/link.png")
    info.external_attr = (stat.S_IFLNK | 0o777) << 16
    z = make_zip(tmp_path / "a.zip", [("recording.json", b"{}"), ("frames/link.png", info)])
    assert_refused(z, tmp_path / "out", r"member frames/link\.png is a link")


@pytest.mark.parametrize("kind", [tarfile.SYMTYPE, tarfile.LNKTYPE])
@pytest.mark.parametrize("zstd", [False, True])
def test_tar_links_are_refused(tmp_path, kind, zstd):
    t = make_tar(tmp_path / "a.tar", [(file_info("recording.json", 2), b"{}"),
                                      (link_info("frames/x.png", kind), None)], zstd=zstd)
    assert archive_kind(t) == ("tar.zst" if zstd else "tar")
    assert_refused(t, tmp_path / "out", r"member frames/x\.png is a link")


def test_tar_device_and_duplicate_members_are_refused(tmp_path):
    fifo = tarfile.TarInfo("pipe")
    fifo.type = tarfile.FIFOTYPE
    t = make_tar(tmp_path / "a.tar", [(file_info("recording.json", 2), b"{}"), (fifo, None)])
    assert_refused(t, tmp_path / "out", "member pipe is not a regular file")
    t = make_tar(tmp_path / "b.tar", [(file_info("x", 1), b"1"), (file_info("./x", 1), b"2")])
    assert_refused(t, tmp_path / "out2", "member x is listed twice")


def test_zip_bomb_is_refused_before_decoding(tmp_path):
    z = make_zip(tmp_path / "bomb.zip", [("recording.json", b"{}"),
                                         ("frames/zeros.bin", bytes(64 << 20))])
    assert z.stat().st_size < 1 << 20
    assert_refused(z, tmp_path / "out", r"bomb\.zip: (unpacks to more than|member frames/zeros"
                                        r"\.bin has a compression ratio)")
    with pytest.raises(RecordingError, match="unpacks to more than"):
        open_recording(z, workdir=tmp_path / "work")
    assert list((tmp_path / "work").iterdir()) == []


def test_zstd_tar_bomb_is_refused(tmp_path):
    t = make_tar(tmp_path / "bomb.tar.zst", [(file_info("zeros.bin", 64 << 20), bytes(64 << 20))],
                 zstd=True)
    assert t.stat().st_size < 1 << 20
    assert_refused(t, tmp_path / "out", r"bomb\.tar\.zst: unpacks to more than")


def test_file_count_and_per_file_limits(tmp_path):
    z = make_zip(tmp_path / "many.zip", [(f"f{k}", b"x") for k in range(11)])
    assert_refused(z, tmp_path / "out", "more than 10 files",
                   ArchiveLimits(max_files=10))
    dirs = []
    for k in range(11):
        info = tarfile.TarInfo(f"d{k}")
        info.type = tarfile.DIRTYPE
        dirs.append((info, None))
    assert_refused(make_tar(tmp_path / "dirs.tar", dirs), tmp_path / "out3", "more than 10 files",
                   ArchiveLimits(max_files=10))
    t = make_tar(tmp_path / "big.tar", [(file_info("big.bin", 5000), bytes(5000))])
    assert_refused(t, tmp_path / "out2", "member big.bin declares 5000 bytes, over the per-file "
                                         "limit of 4096", ArchiveLimits(max_file_bytes=4096))


def test_tar_member_shorter_than_declared_is_refused(tmp_path):
    raw = make_tar(tmp_path / "ok.tar", [(file_info("a.bin", 10000), bytes(10000))]).read_bytes()
    (tmp_path / "cut.tar").write_bytes(raw[:4096])
    assert_refused(tmp_path / "cut.tar", tmp_path / "out", r"cut\.tar: (corrupt|a\.bin)")


def test_corrupt_archive_and_non_archive(tmp_path):
    (tmp_path / "x.zip").write_bytes(b"PK\x03\x04" + bytes(100))
    assert_refused(tmp_path / "x.zip", tmp_path / "out", "corrupt or unsupported archive")
    (tmp_path / "x.txt").write_text("hello")
    with pytest.raises(RecordingError, match="not a .tar, .tar.zst or .zip"):
        extract_archive(tmp_path / "x.txt", tmp_path / "out")


@pytest.mark.parametrize("suffix", [".tar", ".tar.zst", ".zip"])
def test_pack_and_extract_round_trip(tmp_path, suffix):
    src = tmp_path / "src"
    (src / "frames").mkdir(parents=True)
    (src / "recording.json").write_text("{}")
    (src / "frames" / "a.png").write_bytes(bytes(range(256)) * 10)
    archive = pack_folder(src, tmp_path / f"r{suffix}")
    assert archive_kind(archive) == suffix.lstrip(".")
    extract_archive(archive, tmp_path / "out")
    assert (tmp_path / "out" / "frames" / "a.png").read_bytes() == bytes(range(256)) * 10
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["frames", "recording.json"]


def test_pack_refuses_links(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    (src / "recording.json").write_text("{}")
    (src / "link").symlink_to("/etc/passwd")
    with pytest.raises(RecordingError, match="link: is a link"):
        pack_folder(src, tmp_path / "r.zip")
    assert not (tmp_path / "r.zip").exists()
