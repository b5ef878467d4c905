"""The installed module, run with PYTHONPATH at PREFIX's site directory and no LD_LIBRARY_PATH: it loads from
the prefix, finds the installed library by itself, trains, saves and plans.  Usage: installed_module.py PREFIX"""

import pathlib
import sys
import tempfile

import ompl_hnt

prefix = pathlib.Path(sys.argv[1]).resolve()
assert pathlib.Path(ompl_hnt.__file__).resolve().is_relative_to(prefix), ompl_hnt.__file__
assert (pathlib.Path(ompl_hnt.__file__).parent / "ompl_hnt.pyi").exists(), "the type stubs beside the module"
ompl_hnt.set_log_level("warn")
scene = ompl_hnt.load_scene("gen:rooms2d?rows=2&cols=2&seed=1")
model = ompl_hnt.train(scene, progress=False, pairs=2000, nodes=2000, epochs=2, batch=500, width=8, blocks=1)
with tempfile.TemporaryDirectory() as folder:
    model.save(folder + "/m.hnt")
    path = ompl_hnt.plan(ompl_hnt.load_model(folder + "/m.hnt", scene), [2, 2], [18, 18])
assert path.exact, path
print("installed module:", ompl_hnt.__file__, path)
