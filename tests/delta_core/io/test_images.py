import numpy as np
import pytest

from delta_core.errors import RecordingError
from delta_core.io.images import read_color, read_depth, read_header, write_color, write_depth

pytestmark = pytest.mark.unit


def test_depth_png_round_trip_is_exact(tmp_path):
    depth = np.random.default_rng(0).integers(0, 65536, (424, 512)).astype(np.uint16)
    write_depth(tmp_path / "d.png", depth)
    header = read_header(tmp_path / "d.png")
    assert (header.width, header.height, header.channels, header.pixel_type) == (
        512, 424, 1, "uint16")
    np.testing.assert_array_equal(read_depth(tmp_path / "d.png", (512, 424)), depth)


def test_colour_round_trip_png_exact_jpeg_close(tmp_path):
    v, u = np.mgrid[0:60, 0:80]
    rgb = np.stack([u * 3, v * 4, (u + v) % 256], -1).astype(np.uint8)
    write_color(tmp_path / "c.png", rgb)
    write_color(tmp_path / "c.jpg", rgb)
    np.testing.assert_array_equal(read_color(tmp_path / "c.png", (80, 60)), rgb)
    jpeg = read_color(tmp_path / "c.jpg", (80, 60)).astype(int)
    assert np.abs(jpeg - rgb).mean() < 3


def test_grey_colour_is_replicated(tmp_path):
    import OpenImageIO as oiio

    grey = np.arange(12, dtype=np.uint8).reshape(3, 4, 1) * 20
    out = oiio.ImageOutput.create(str(tmp_path / "g.png"))
    out.open(str(tmp_path / "g.png"), oiio.ImageSpec(4, 3, 1, "uint8"))
    out.write_image(grey)
    out.close()
    rgb = read_color(tmp_path / "g.png", (4, 3))
    assert rgb.shape == (3, 4, 3) and (rgb == grey).all()


def test_refusals_name_the_file_and_the_rule(tmp_path):
    rgb = np.zeros((10, 12, 3), np.uint8)
    write_color(tmp_path / "c.png", rgb)
    write_depth(tmp_path / "d.png", np.ones((10, 12), np.uint16))
    with pytest.raises(RecordingError, match=r"c\.png: depth image must be single-channel 16-bit"):
        read_depth(tmp_path / "c.png", (12, 10))
    with pytest.raises(RecordingError, match=r"d\.png: depth image is 12x10, the manifest "
                                             r"declares 12x11"):
        read_depth(tmp_path / "d.png", (12, 11))
    with pytest.raises(RecordingError, match=r"d\.png: colour image must be 8-bit"):
        read_color(tmp_path / "d.png", (12, 10))
    with pytest.raises(RecordingError, match=r"nope\.png: missing image"):
        read_depth(tmp_path / "nope.png", (12, 10))
    (tmp_path / "junk.png").write_bytes(b"not an image at all")
    with pytest.raises(RecordingError, match=r"junk\.png: unreadable image"):
        read_depth(tmp_path / "junk.png", (12, 10))


@pytest.mark.parametrize("suffix", [".png", ".jpg"])
def test_truncated_images_are_refused(tmp_path, suffix):
    rng = np.random.default_rng(1)
    path = tmp_path / f"x{suffix}"
    if suffix == ".png":
        write_depth(path, rng.integers(0, 4000, (120, 160)).astype(np.uint16))
    else:
        write_color(path, rng.integers(0, 256, (120, 160, 3)).astype(np.uint8))
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    read = read_depth if suffix == ".png" else read_color
    with pytest.raises(RecordingError, match=rf"x\{suffix}: unreadable or truncated image"):
        read(path, (160, 120))
