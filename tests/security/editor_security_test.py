#!/usr/bin/env python3
"""Issue 14's attacks on the editor server (items 4, 8, 9, 10; docs/security.md): scenes whose
tessellation, CSG, clipping or rendering would take minutes answer within the request's
deadline with a clear error; a newer render cancels the one it supersedes; other requests and
Ctrl+C never wait for a render; slow sockets (slowloris) lock nobody out; another site's page
gets no answer from an API endpoint; the editor reads no file outside the scene's folder and
quotes none into its messages.
    python3 tests/security/editor_security_test.py build/apps/render3d/render3d
"""
import json
import os
import signal
import socket
import sys
import tempfile
import threading
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "editor"))
from editor_server import EditorServer  # noqa: E402

R3D = None

# 108 s in OpenSCAD's way (a Nef boolean each); far over any deadline here too.
SLOW_CSG = "difference() { cube(40, center = true);\n" + "".join(
    f"  rotate([{7 * i}, {11 * i}, 0]) cylinder(h = 60, r = {2 + i % 5}, center = true, $fn = 64);\n"
    for i in range(21)) + "}\n"


def stop(server):
    status = server.stop()
    server.proc.stdout.close()
    server.proc.stderr.close()
    return status


class EditorSecurity(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = os.path.join(cls.tmp.name, "project")
        os.mkdir(cls.dir)
        cls.scene = os.path.join(cls.dir, "scene.scad")
        with open(cls.scene, "w") as f:
            f.write("cube(1);\n")
        cls.server = EditorServer(R3D, cls.scene, extra=["--max-time", "2"])
        # For cancellations: a deadline far away, so that only the cancel can end the render.
        cls.patient = EditorServer(R3D, cls.scene, extra=["--max-time", "60"])

    @classmethod
    def tearDownClass(cls):
        stop(cls.server)
        stop(cls.patient)
        cls.tmp.cleanup()

    def render(self, source, server=None, **fields):
        t0 = time.time()
        status, r = (server or self.server).post("/api/render", {"source": source, "imgsize": "64,48", **fields})
        return status, r, time.time() - t0

    def first_error(self, r):
        errors = [d["message"] for d in r.get("diagnostics", []) if d.get("severity") == "error"]
        return errors[0] if errors else r.get("error", "")

    # ---- item 4: every stage bounded, cancelled, and never holding the others up ----

    def test_huge_sphere_is_refused_from_its_estimate(self):
        status, r, spent = self.render("sphere(1, $fn = 1e5);")
        self.assertFalse(r["ok"])
        self.assertIn("sphere() would make", self.first_error(r))
        self.assertLess(spent, 2, "refused before any triangle is made")

    def test_polygon_of_identical_paths_answers_quickly(self):
        pts = [[10 * __import__("math").cos(a / 50), 10 * __import__("math").sin(a / 50)] for a in range(314)]
        paths = [list(range(len(pts)))] * 1024
        status, r, spent = self.render(f"linear_extrude(1) polygon({json.dumps(pts)}, {json.dumps(paths)});")
        self.assertEqual(status, 200)
        self.assertLess(spent, 4, f"answered within the deadline ({self.first_error(r)})")

    def test_too_many_samples_are_refused_before_rendering(self):
        status, r, spent = self.render("cube(1);", imgsize="4096,4096", aa=16)
        self.assertEqual(status, 400)
        self.assertIn("samples", r["error"])
        self.assertLess(spent, 2)

    # The margins past a deadline or a cancel allow for one stretch of a boolean without a
    # cancellation point (CGAL's intersection filtering) on a loaded machine; without the
    # cancellation these renders take minutes.
    def test_slow_csg_times_out_at_the_deadline(self):
        status, r, spent = self.render(SLOW_CSG)
        self.assertFalse(r["ok"])
        self.assertIn("timed out after 2 s", self.first_error(r))
        self.assertNotIn("cancelled", r)
        self.assertLess(spent, 8, "stopped inside the CSG, soon after its deadline")

    def test_a_big_sphere_is_stopped_by_the_deadline(self):
        # 2000 fragments: 4 million triangles, within the step budget; tessellation and
        # rendering are stopped by the deadline (or it finishes within it).
        status, r, spent = self.render("sphere(10, $fn = 2000);", imgsize="800,600")
        self.assertLess(spent, 8, self.first_error(r))
        if not r["ok"]:
            self.assertIn("timed out after 2 s", self.first_error(r))

    def test_a_newer_render_cancels_the_one_it_supersedes(self):
        answers = {}

        def slow():
            answers["slow"] = self.render(SLOW_CSG, server=self.patient)

        t = threading.Thread(target=slow)
        t.start()
        time.sleep(0.5)
        answers["quick"] = self.render("sphere(2);", server=self.patient)
        t.join()
        status, r, spent = answers["slow"]
        self.assertFalse(r["ok"])
        self.assertTrue(r.get("cancelled"), r)
        self.assertIn("a newer render replaced this one", self.first_error(r))
        self.assertLess(spent, 6, "cancelled soon after the newer request")
        self.assertTrue(answers["quick"][1]["ok"], answers["quick"][1])

    def test_cancel_endpoint_stops_the_render(self):
        answers = {}
        t = threading.Thread(target=lambda: answers.setdefault("slow", self.render(SLOW_CSG, server=self.patient)))
        t.start()
        time.sleep(0.5)
        status, r = self.patient.post("/api/cancel", {})
        t.join()
        self.assertEqual(status, 200)
        self.assertTrue(r["cancelled"])
        self.assertTrue(answers["slow"][1].get("cancelled"), answers["slow"][1])
        self.assertLess(answers["slow"][2], 4)

    def test_other_requests_do_not_wait_for_a_render(self):
        t = threading.Thread(target=lambda: self.render(SLOW_CSG))
        t.start()
        time.sleep(0.3)
        try:
            for path in ("/", "/editor.js", "/api/source", "/api/objects", "/api/pick?x=1&y=1", "/api/image.png"):
                t0 = time.time()
                status = self.server.request(path)[0]
                self.assertIn(status, (200, 404), path)
                self.assertLess(time.time() - t0, 0.5, f"{path} answered during a render")
        finally:
            t.join()

    def test_ctrl_c_stops_the_server_within_a_second_during_a_render(self):
        scene = os.path.join(self.dir, "other.scad")
        with open(scene, "w") as f:
            f.write("cube(1);\n")
        server = EditorServer(R3D, scene, extra=["--max-time", "60"])
        def render():
            try:
                server.request("/api/render", {"source": SLOW_CSG, "imgsize": "64,48"})
            except OSError:
                pass  # the server is gone: that is the point

        t = threading.Thread(target=render)
        t.start()
        time.sleep(1)
        t0 = time.time()
        server.proc.send_signal(signal.SIGINT)
        try:
            status = server.proc.wait(5)
        finally:
            if server.proc.poll() is None:
                server.proc.kill()
        spent = time.time() - t0
        t.join()
        server.proc.stdout.close()
        server.proc.stderr.close()
        self.assertEqual(status, 0)
        self.assertLess(spent, 1.0, "Ctrl+C ends the editor within a second")

    # ---- item 8: slow clients ----

    def test_a_client_is_served_while_50_slow_sockets_are_open(self):
        slow = []
        try:
            for i in range(50):
                s = socket.create_connection(("127.0.0.1", self.server.port))
                s.sendall(b"GET /api/source HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n" % self.server.port)
                slow.append(s)
            time.sleep(0.5)
            for s in slow:  # one more header line each, as slowloris drips them
                try:
                    s.sendall(b"X-a: b\r\n")
                except OSError:
                    pass
            t0 = time.time()
            src = self.server.get("/api/source")
            self.assertEqual(src["source"], "cube(1);\n")
            self.assertLess(time.time() - t0, 2, "served at once")
        finally:
            for s in slow:
                s.close()

    def test_a_slow_request_is_closed_at_its_deadline(self):
        s = socket.create_connection(("127.0.0.1", self.server.port))
        s.settimeout(20)
        t0 = time.time()
        closed = False
        try:
            s.sendall(b"GET /api/source HTTP/1.1\r\n")
            while time.time() - t0 < 20:
                time.sleep(0.5)
                s.sendall(b"X-a: b\r\n")
        except OSError:
            closed = True
        finally:
            s.close()
        self.assertTrue(closed, "a request dripping a line every 0.5 s is cut off")
        self.assertLess(time.time() - t0, 15, "within about 10 s")

    # ---- item 9: another site's page ----

    def test_api_refuses_another_sites_page(self):
        self.assertTrue(self.render("cube(2);")[1]["ok"])
        own = f"http://127.0.0.1:{self.server.port}"
        for path in ("/api/pick?x=10&y=10&deep=1", "/api/ids.png", "/api/image.png", "/api/source", "/api/objects"):
            for headers in ({"Sec-Fetch-Site": "cross-site"}, {"Sec-Fetch-Site": "same-site"},
                            {"Origin": "http://evil.example"}, {"Referer": "http://evil.example/page.html"},
                            {"Referer": "http://127.0.0.1:1/"}):
                status = self.server.request(path, headers=headers)[0]
                self.assertEqual(status, 403, f"{path} with {headers}")
            for headers in ({"Sec-Fetch-Site": "same-origin", "Referer": own + "/"}, {"Sec-Fetch-Site": "none"}, {}):
                self.assertEqual(self.server.request(path, headers=headers)[0], 200, f"{path} with {headers}")
        status = self.server.request("/api/render", {"source": "cube(1);"}, headers={"Sec-Fetch-Site": "cross-site"})[0]
        self.assertEqual(status, 403)

    # ---- item 10: no other file read, none quoted ----

    def test_no_file_outside_the_scene_folder_is_read(self):
        secret = os.path.join(self.tmp.name, "secret.dat")
        with open(secret, "w") as f:
            f.write("hunter2-the-password 1 2\n")
        link = os.path.join(self.dir, "inside.dat")
        if not os.path.lexists(link):
            os.symlink(secret, link)
        for source in (f'surface(file = "{secret}");', 'surface(file = "../secret.dat");',
                       'surface(file = "inside.dat");', f"include <{secret}>", 'import("/etc/passwd");',
                       'surface(file = "/etc/passwd");'):
            status, r, _ = self.render(source)
            text = json.dumps(r)
            self.assertFalse(r["ok"], source)
            self.assertIn("outside the scene's folder", self.first_error(r), source)
            self.assertNotIn("hunter2", text, source)
            self.assertNotIn("root:x", text, source)

    def test_files_in_the_scene_folder_are_still_read(self):
        with open(os.path.join(self.dir, "h.dat"), "w") as f:
            f.write("1 2\n3 4\n")
        status, r, _ = self.render('surface(file = "h.dat");')
        self.assertTrue(r["ok"], self.first_error(r))

    def test_data_file_words_are_quoted_short(self):
        with open(os.path.join(self.dir, "words.dat"), "w") as f:
            f.write("root:x:0:0:root:/root:/bin/bash\n")
        status, r, _ = self.render('surface(file = "words.dat");')
        message = self.first_error(r)
        self.assertIn("is not a number", message)
        self.assertNotIn("/bin/bash", message)
        self.assertNotIn("root:/root", message)


if __name__ == "__main__":
    R3D = sys.argv.pop(1)
    unittest.main(verbosity=2)
