# Run by the wheel's Python inside the bare Debian 12 root (tests/wheel/run.sh).
import sys
import render3d

img = render3d.render_file(sys.argv[1], imgsize=(320, 240), aa=2)
render3d.write_image(img, sys.argv[2])
print("render3d", render3d.__version__, "rendered", sys.argv[2])

# The root has no OpenImageIO: formats beyond PNG must fail with an error that says so.
try:
    render3d.write_image(img, "/test/wheel.jpg")
except Exception as e:  # the module's IoError
    assert "OpenImageIO" in str(e) or "librender3d_oiio" in str(e), e
    print("JPEG without OpenImageIO:", e)
else:
    raise SystemExit("writing a JPEG without OpenImageIO did not fail")
