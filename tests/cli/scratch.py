"""A test case with a scratch folder of its own, removed after each test, and scene files in it."""
import os
import tempfile
import unittest


class ScratchDirTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def scene(self, name, text):
        """Writes `text` to `name` in the scratch folder; its path."""
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path
