"""Prints where meson installs the gelview module for this python3 under PREFIX: the first
directory on its sys.path that is PREFIX/lib/.../dist-packages or site-packages (Debian's
python3: /usr/lib/python3/dist-packages for /usr, /usr/local/lib/python3.X/dist-packages for
/usr/local), else PREFIX/lib/python3.X/site-packages (then put it on PYTHONPATH), relative to
PREFIX. Usage: python3 site_dir.py PREFIX"""
import os
import sys

prefix = os.path.normpath(sys.argv[1])
for d in sys.path:
    d = os.path.normpath(d) if d else ""
    if d.startswith(prefix + os.sep + "lib" + os.sep) and os.path.basename(d) in ("dist-packages", "site-packages"):
        print(os.path.relpath(d, prefix))
        break
else:
    print(os.path.join("lib", "python%d.%d" % sys.version_info[:2], "site-packages"))
