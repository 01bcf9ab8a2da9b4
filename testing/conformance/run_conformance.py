#!/usr/bin/env python3
"""VTK's own GPU ray-cast tests as Raystage's conformance suite (issue 20).

Selects, by their content, the C++ regression tests of a VTK checkout's
Rendering/Volume/Testing/Cxx that draw through vtkGPUVolumeRayCastMapper's public
API (see select_tests), builds them into one executable against the installed
ParaView VTK (testing/conformance/CMakeLists.txt: a create_test_sourcelist driver,
as VTK's own), runs each twice on this machine -- VTK's stock mapper, then with
the Raystage object-factory override (VTK_AUTOLOAD_PATH=<factory folder>) -- and
writes a table: stock ok, Raystage ok, RMSE between the two images, and VTK's own
image-difference verdict (vtkTesting::RegressionTest at the test's threshold).

VTK's baselines are content links (Data/Baseline/*.png.sha512) into Kitware's data
store, which this script never downloads; pyvista/vtk-data holds none of them.
So VTK's verdict is taken against the stock image of the same machine.

Usage (run with a Python that has ParaView's vtkmodules and numpy: /usr/bin/python3):
  run_conformance.py --vtk-source DIR --vtk-data DIR --build DIR --out DIR
                     [--factory DIR] [--stock-only] [-R REGEX] [--timeout S]
"""
import argparse
import csv
import glob
import json
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS_DIR = "Rendering/Volume/Testing/Cxx"
USES_GPU = re.compile(r"\b(vtkGPUVolumeRayCastMapper|vtkSmartVolumeMapper|vtkMultiVolume)\b")
# Another volume mapper draws (part of) the image: not a test of the GPU ray caster's API.
OTHER_MAPPERS = re.compile(r"\b(vtkFixedPointVolumeRayCastMapper|vtkMultiBlockVolumeMapper|"
                           r"vtkUnstructuredGridVolume\w*|vtkProjectedTetrahedraMapper)\b")
# OpenGL-level classes of the stock implementation: not the public API.
INTERNALS = re.compile(r"#include\s+[\"<](vtkOpenGLGPUVolumeRayCastMapper|vtkVolumeShaderComposer|"
                       r"vtkOpenGLVolume\w*)\.h")
INCLUDE = re.compile(r"#include\s+[\"<]([\w/.]+\.h)[\">]")
DATA = re.compile(r"\"(Data/[^\"]+)\"")
THRESHOLD = re.compile(r"vtkRegressionTestImageThreshold\s*\([^,]+,\s*([0-9.eE+-]+)\s*\)")
# VTK's error and warning output: the output window's "ERROR: In ..." / "Warning: In ..."
# and, once the driver has called vtkLogger::Init, loguru's "... ERR| ..." / "WARN| ...".
ERROR_LINE = re.compile(r"^(ERROR|Warning|Generic Warning|Generic Error)\b|\b(ERROR|Warning): In\b|"
                        r"\s(ERR|WARN)\|\s")
ANSI = re.compile(r"\x1b\[[0-9;]*m")
SKIP_CODE = 125
# A run kept without its exit code: a crash is still in its log (VTK's loguru says it).
CAUGHT_SIGNAL = re.compile(r"Loguru caught a signal: (SIG\w+)")
SIGNALS = {"SIGSEGV": 11, "SIGABRT": 6, "SIGFPE": 8, "SIGBUS": 7, "SIGILL": 4}
MAPPER_LINE = re.compile(r"conformance: vtkGPUVolumeRayCastMapper::New\(\) makes a (\w+)")


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--vtk-source", required=True, help="a VTK source checkout")
    parser.add_argument("--vtk-data", default="", help="VTK's test data (holding Data/)")
    parser.add_argument("--build", required=True, help="build folder of the test executable")
    parser.add_argument("--out", required=True, help="folder of the images and the table")
    parser.add_argument("--factory", default="",
                        help="folder of the Raystage factory library (default: the library "
                        "exporting vtkLoad found under --project-build)")
    parser.add_argument("--project-build", default="", help="Raystage's build folder")
    parser.add_argument("--stock-only", action="store_true", help="run the stock mapper only")
    parser.add_argument("--stock-from", default="",
                        help="the --out of an earlier run: take its stock runs instead")
    parser.add_argument("-R", "--regex", default="", help="run only the tests matching")
    parser.add_argument("--timeout", type=float, default=300.0, help="seconds per run")
    return parser.parse_args()


def listed_tests(cxx_dir):
    """The test files VTK's Cxx/CMakeLists.txt lists (name[,OPTIONS] entries)."""
    text = open(os.path.join(cxx_dir, "CMakeLists.txt")).read()
    return sorted(set(re.findall(r"^\s*(\w+)\.cxx", text, re.M)))


def installed(header, include_dirs):
    return any(os.path.exists(os.path.join(d, header)) for d in include_dirs)


def exclusion(source, include_dirs):
    """Why a listed test is not part of the suite, or None when it is."""
    if not USES_GPU.search(source):
        return "does not use vtkGPUVolumeRayCastMapper, vtkSmartVolumeMapper or vtkMultiVolume"
    other = OTHER_MAPPERS.search(source)
    if other:
        return "renders with %s too" % other.group(1)
    internal = INTERNALS.search(source)
    if internal:
        return "uses the stock implementation's %s.h" % internal.group(1)
    missing = [h for h in INCLUDE.findall(source) if "/" not in h and
               not installed(h, include_dirs)]
    if missing:
        return "needs %s, not in the installed VTK" % ", ".join(sorted(set(missing)))
    return None


def select_tests(cxx_dir, include_dirs):
    """(selected [(name, source)], excluded [(name, reason)]) of the listed tests."""
    selected, excluded = [], []
    for name in listed_tests(cxx_dir):
        path = os.path.join(cxx_dir, name + ".cxx")
        if not os.path.exists(path):
            excluded.append((name, "listed but absent from the checkout"))
            continue
        source = open(path, errors="replace").read()
        why = exclusion(source, include_dirs)
        if why:
            excluded.append((name, why))
        else:
            selected.append((name, source))
    return selected, excluded


def missing_data(source, data_root):
    """The Data/ files the test reads that the data folder lacks (a prefix like
    Data/headsq/quarter counts when its numbered files are there)."""
    missing = []
    for name in sorted(set(DATA.findall(source))):
        path = os.path.join(data_root, name)
        if not os.path.exists(path) and not glob.glob(path + ".*"):
            missing.append(name)
    return missing


def threshold_of(source):
    """The threshold VTK's own run compares with: the test's explicit one,
    vtkRegressionTestImage's 0.15, or the testing interactor's 10 (iren->Start)."""
    match = THRESHOLD.search(source)
    if match:
        return float(match.group(1))
    if "vtkRegressionTestImage(" in source or "vtkTesting::Test(" in source:
        return 0.15
    return 10.0


def build(args, names):
    """Configures and builds the one executable of the selected tests."""
    cxx_dir = os.path.join(os.path.abspath(args.vtk_source), TESTS_DIR)
    configure = ["cmake", "-S", HERE, "-B", args.build, "-G", "Ninja",
                 "-DCMAKE_BUILD_TYPE=Release", "-DVTK_TESTS_DIR=" + cxx_dir,
                 "-DCONFORMANCE_TESTS=" + ";".join(names)]
    subprocess.run(configure, check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", args.build, "-j", str(os.cpu_count() or 2)], check=True)
    return os.path.join(args.build, "RaystageConformanceTests")


class Run:
    """One run of one test: exit code (None on timeout), output, error lines, image."""

    def __init__(self, exe, name, mode, args, env):
        folder = os.path.join(args.out, mode)
        os.makedirs(folder, exist_ok=True)
        self.image = os.path.join(folder, name + ".png")
        if exe is None:
            self.load(folder, name)
            return
        if os.path.exists(self.image):
            os.remove(self.image)
        # A baseline that does not exist: vtkTesting then writes the test's image to -T.
        missing = os.path.join(args.out, "no-baseline", name + ".png")
        command = [exe, name, "-D", os.path.abspath(args.vtk_data or "."), "-T", folder,
                   "-V", missing]
        start = time.time()
        try:
            done = subprocess.run(command, env=env, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, timeout=args.timeout)
            self.code, output = done.returncode, done.stdout.decode(errors="replace")
        except subprocess.TimeoutExpired as expired:
            self.code, output = None, (expired.stdout or b"").decode(errors="replace")
        self.seconds = time.time() - start
        with open(os.path.join(folder, name + ".log"), "w") as log:
            log.write(output)
        with open(os.path.join(folder, name + ".json"), "w") as stream:
            json.dump({"code": self.code, "seconds": self.seconds}, stream)
        self.read_output(output)

    def read_output(self, output):
        lines = ANSI.sub("", output).splitlines()
        self.errors = [line.strip() for line in lines if ERROR_LINE.search(line)]
        mapper = MAPPER_LINE.search(output)
        self.mapper = mapper.group(1) if mapper else "?"
        self.has_image = os.path.exists(self.image)

    def load(self, folder, name):
        """A run made before (--stock-from): its log, image and exit code (1, the
        code of a test that found no baseline, when the run kept none)."""
        record = os.path.join(folder, name + ".json")
        self.code, self.seconds = 1, 0.0
        if os.path.exists(record):
            with open(record) as stream:
                data = json.load(stream)
            self.code, self.seconds = data["code"], data["seconds"]
        with open(os.path.join(folder, name + ".log"), errors="replace") as log:
            output = log.read()
        if not os.path.exists(record) and CAUGHT_SIGNAL.search(output):
            self.code = -SIGNALS.get(CAUGHT_SIGNAL.search(output).group(1), 1)
        self.read_output(output)

    def ok(self):
        """Ended by itself (no crash, no timeout), wrote its image, said no error."""
        return self.status() == "ok"

    def status(self):
        if self.code is None:
            return "timeout"
        if self.code == SKIP_CODE:
            return "skipped"
        if self.code < 0 or self.code > 1:
            return "crash (%d)" % self.code
        if not self.has_image:
            return "no image"
        return "errors" if self.errors else "ok"


def exports_vtk_load(path):
    done = subprocess.run(["nm", "-D", "--defined-only", path], stdout=subprocess.PIPE,
                          stderr=subprocess.DEVNULL)
    return re.search(rb"\bT vtkLoad$", done.stdout, re.M) is not None


def find_factory(project_build):
    """The folder of the library under project_build that exports vtkLoad (VTK's
    dynamic object-factory entry point), or ''."""
    for path in sorted(glob.glob(os.path.join(project_build, "**", "*.so"), recursive=True)):
        if "conformance" not in path and exports_vtk_load(path):
            return os.path.dirname(path)
    return ""


def stock_run(exe, name, args):
    """The stock run of a test: made now, or taken from --stock-from's folder."""
    if args.stock_from and os.path.exists(os.path.join(args.stock_from, "stock", name + ".log")):
        earlier = argparse.Namespace(**vars(args))
        earlier.out = os.path.abspath(args.stock_from)
        return Run(None, name, "stock", earlier, None)
    return Run(exe, name, "stock", args, environment(""))


def environment(factory):
    env = dict(os.environ)
    env.pop("VTK_AUTOLOAD_PATH", None)
    if factory:
        env["VTK_AUTOLOAD_PATH"] = os.path.abspath(factory)
    return env


def read_rgb(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(dims[1], dims[0], -1)[:, :, :3].astype("float64")


def rmse(a_path, b_path):
    """(RMSE, max) over RGB in /255, or None when the sizes differ."""
    import numpy
    a, b = read_rgb(a_path), read_rgb(b_path)
    if a.shape != b.shape:
        return None
    diff = a - b
    return float(numpy.sqrt(numpy.mean(diff * diff))), float(numpy.max(numpy.abs(diff)))


def vtk_verdict(image, valid, threshold, temp):
    """VTK's vtkTesting::RegressionTest of image against valid at the test's threshold."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.vtkTestingRendering import vtkTesting
    reader = vtkPNGReader()
    reader.SetFileName(image)
    testing = vtkTesting()
    for argument in ("-V", valid, "-T", temp):
        testing.AddArgument(argument)
    sys.stdout.flush()
    devnull = os.open(os.devnull, os.O_WRONLY)
    saved = os.dup(1)
    os.dup2(devnull, 1)  # its DartMeasurement lines
    try:
        result = testing.RegressionTest(reader, threshold)
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
        os.close(saved)
    word = "pass" if result == vtkTesting.PASSED else "FAIL"
    return "%s (error %.3g, threshold %g)" % (word, testing.GetImageDifference(), threshold)


COLUMNS = ("test", "data", "stock", "stock mapper", "Raystage", "Raystage mapper",
           "RMSE /255", "max /255", "VTK verdict", "first error (Raystage, else stock)")


def row_of(name, source, args, stock, raystage):
    """One table row; compares the images when both runs wrote one."""
    missing = missing_data(source, args.vtk_data) if args.vtk_data else ["(no --vtk-data)"]
    error, worst, verdict = "", "", ""
    threshold = threshold_of(source)
    if raystage and stock.has_image and raystage.has_image:
        difference = rmse(stock.image, raystage.image)
        if difference is None:
            error, worst = "size differs", ""
        else:
            error, worst = "%.3f" % difference[0], "%.0f" % difference[1]
        temp = os.path.join(args.out, "difference")
        os.makedirs(temp, exist_ok=True)
        verdict = vtk_verdict(raystage.image, stock.image, threshold, temp)
    errors = (raystage.errors if raystage and raystage.errors else stock.errors)
    return {
        "test": name, "data": "missing " + ", ".join(missing) if missing else "yes",
        "stock": stock.status(), "stock mapper": stock.mapper,
        "Raystage": raystage.status() if raystage else "", "Raystage mapper":
        raystage.mapper if raystage else "", "RMSE /255": error, "max /255": worst,
        "VTK verdict": verdict,
        "first error (Raystage, else stock)": errors[0][:140] if errors else ""}


def summary(rows, excluded):
    ran = [r for r in rows if r["Raystage"]]
    agree = [r for r in ran if r["RMSE /255"] not in ("", "size differs") and
             float(r["RMSE /255"]) <= 2.0]
    lines = [
        "%d tests selected, %d excluded; stock ok: %d" % (
            len(rows), len(excluded), sum(r["stock"] == "ok" for r in rows)),
    ]
    if ran:
        lines.append("under the Raystage override: %d of %d ok (no crash, no error output, "
                     "an image); %d within 2/255 RMSE of stock; VTK verdict pass: %d" % (
                         sum(r["Raystage"] == "ok" for r in ran), len(ran), len(agree),
                         sum(r["VTK verdict"].startswith("pass") for r in ran)))
    return lines


def write_table(args, rows, excluded):
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "conformance.csv"), "w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    lines = ["# Raystage conformance: VTK's GPU ray-cast tests", ""] + summary(rows, excluded)
    lines += ["", "VTK's baselines (Data/Baseline/*.png.sha512) are not available here: "
              "the verdict is vtkTesting::RegressionTest of the Raystage image against "
              "the stock image of the same machine, at the test's own threshold.", "",
              "| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for row in rows:
        lines.append("| " + " | ".join(row[c].replace("|", "/") for c in COLUMNS) + " |")
    lines += ["", "## Excluded", "", "| test | why |", "|---|---|"]
    lines += ["| %s | %s |" % item for item in excluded]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "conformance.md"), "w") as stream:
        stream.write(text)
    return text


def main():
    args = parse_args()
    args.out, args.build = os.path.abspath(args.out), os.path.abspath(args.build)
    if not args.stock_only and not args.factory and args.project_build:
        args.factory = find_factory(args.project_build)
    if not args.stock_only and not args.factory:
        sys.exit("run_conformance: no Raystage factory library (one exporting vtkLoad) "
                 "found; give --factory DIR or --stock-only")
    print("factory: %s" % (args.factory or "none (stock only)"), flush=True)
    cxx_dir = os.path.join(args.vtk_source, TESTS_DIR)
    if not os.path.isdir(cxx_dir):
        sys.exit("run_conformance: no %s in %s" % (TESTS_DIR, args.vtk_source))
    selected, excluded = select_tests(cxx_dir, ["/usr/include/paraview-5.11"])
    exe = build(args, [name for name, _ in selected])
    rows = []
    for name, source in selected:
        if args.regex and not re.search(args.regex, name):
            continue
        stock = stock_run(exe, name, args)
        raystage = None if args.stock_only else Run(exe, name, "raystage", args,
                                                    environment(args.factory))
        rows.append(row_of(name, source, args, stock, raystage))
        print("%-52s stock %-9s Raystage %-9s RMSE %s" % (
            name, rows[-1]["stock"], rows[-1]["Raystage"] or "-", rows[-1]["RMSE /255"] or "-"),
            flush=True)
    print(write_table(args, rows, excluded))


if __name__ == "__main__":
    main()
