#!/usr/bin/env python3
"""tools/check_layers.py on a copy of the checkout with one fault planted at a time.

Each case must make the check fail with the line that names the fault; the
unchanged copy must pass. Usage: check_layers_test.py [ROOT]
"""

from __future__ import annotations

import shutil
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import check_layers  # noqa: E402

# The checkout to copy: the first argument unless it is an option of unittest's.
ROOT = Path(sys.argv.pop(1) if len(sys.argv) > 1 and not sys.argv[1].startswith("-")
            else Path(__file__).resolve().parent.parent).resolve()


class PlantedFaults(unittest.TestCase):
    def setUp(self) -> None:
        self.tmp = tempfile.TemporaryDirectory()
        self.copy = Path(self.tmp.name)
        (self.copy / "docs").mkdir()
        shutil.copy(ROOT / "docs" / "architecture.md", self.copy / "docs")
        shutil.copytree(ROOT / "src", self.copy / "src",
                        ignore=lambda _, names: [n for n in names if n.endswith((".py", ".md"))])
        shutil.copytree(ROOT / "tests" / "unit", self.copy / "tests" / "unit")
        shutil.copy(ROOT / "tests" / "CMakeLists.txt", self.copy / "tests")

    def tearDown(self) -> None:
        self.tmp.cleanup()

    def edit(self, relative: str, old: str, new: str) -> None:
        path = self.copy / relative
        text = path.read_text()
        self.assertIn(old, text, f"{relative} no longer holds the text this case edits")
        path.write_text(text.replace(old, new, 1))

    def plant_include(self, relative: str, include: str) -> int:
        """Adds `include` after the file's first line; returns its line number."""
        path = self.copy / relative
        lines = path.read_text().splitlines(keepends=True)
        path.write_text(lines[0] + include + "\n" + "".join(lines[1:]))
        return 2

    def problems(self) -> list[str]:
        return check_layers.check(self.copy)

    def test_the_unchanged_copy_passes(self) -> None:
        self.assertEqual(self.problems(), [])

    def test_an_upward_include_names_file_line_and_include(self) -> None:
        line = self.plant_include("src/sim/world.cpp", '#include "harness/runner.hpp"')
        self.assertIn(f'src/sim/world.cpp:{line}: #include "harness/runner.hpp": upward include: '
                      f"harness is above sim (harness depends on sim)", self.problems())

    def test_an_undeclared_include_names_file_line_and_include(self) -> None:
        line = self.plant_include("src/tactile/micronav.cpp", '#include "sim/world.hpp"')
        self.assertIn(f'src/tactile/micronav.cpp:{line}: #include "sim/world.hpp": undeclared include: '
                      f'sim is not in the "may include" of tactile in docs/architecture.md', self.problems())

    def test_a_stale_row_entry_fails(self) -> None:
        self.edit("docs/architecture.md", "| core, render | MuJoCo, Eigen, OpenCV |",
                  "| core, render, sim | MuJoCo, Eigen, OpenCV |")
        self.assertTrue(any(p.startswith("docs/architecture.md: vision may include sim, but no file")
                            for p in self.problems()), self.problems())

    def test_a_link_without_its_include_fails(self) -> None:
        self.edit("src/grasp/CMakeLists.txt", "PUBLIC oac_vision oac_sim", "PUBLIC oac_vision oac_robot oac_sim")
        self.assertIn("src/grasp/CMakeLists.txt: oac_grasp links oac_robot, which none of its files includes",
                      self.problems())

    def test_an_include_without_its_link_fails(self) -> None:
        self.edit("src/grasp/CMakeLists.txt", "PUBLIC oac_vision oac_sim", "PUBLIC oac_vision")
        self.assertTrue(any(p.startswith("src/grasp/CMakeLists.txt: oac_grasp includes sim (src/grasp/")
                            and p.endswith("but does not link oac_sim") for p in self.problems()),
                        self.problems())

    def test_a_header_dependency_linked_private_fails(self) -> None:
        self.edit("src/grasp/CMakeLists.txt", "PUBLIC oac_vision oac_sim", "PUBLIC oac_sim PRIVATE oac_vision")
        self.assertIn("src/grasp/CMakeLists.txt: oac_grasp links oac_vision PRIVATE, but a header of it includes "
                      "vision: link it PUBLIC", self.problems())

    def test_a_unit_test_including_above_its_library_fails(self) -> None:
        line = self.plant_include("tests/unit/grasp/test_auto_grasp.cpp", '#include "harness/typed_params.hpp"')
        self.assertIn(f'tests/unit/grasp/test_auto_grasp.cpp:{line}: #include "harness/typed_params.hpp": a unit '
                      f"test of grasp includes harness, which oac_grasp does not link; move the test up or name "
                      f"the library in tests/CMakeLists.txt", self.problems())

    def test_a_unit_test_may_include_what_its_library_reaches_and_its_named_extras(self) -> None:
        self.plant_include("tests/unit/grasp/test_auto_grasp.cpp", '#include "core/rng.hpp"')  # grasp reaches core
        self.plant_include("tests/unit/grasp/test_hand_grasp.cpp", '#include "tactile/pad.hpp"')  # a named extra
        self.assertEqual(self.problems(), [])

    def test_a_declared_cycle_fails(self) -> None:
        self.edit("docs/architecture.md", "| nothing | none |", "| sim | none |")
        self.assertIn("docs/architecture.md: the declared layers form a cycle: core -> sim -> core", self.problems())


if __name__ == "__main__":
    unittest.main()
