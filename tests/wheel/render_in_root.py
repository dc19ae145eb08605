# Run by the wheel's Python inside the bare Debian 12 root (tests/wheel/run.sh).
import sys
import render3d

img = render3d.render_file(sys.argv[1], imgsize=(320, 240), aa=2)
render3d.write_image(img, sys.argv[2])
print("render3d", render3d.__version__, "rendered", sys.argv[2])
