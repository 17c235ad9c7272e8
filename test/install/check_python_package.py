"""Run by run_consumer.cmake with PYTHONPATH at the installed site-packages folder alone: the
installed package imports, uses the installed libraries and configuration, and classifies."""

import os
import pathlib
import site

import numpy as np

import pcl_grasp

prefix = pathlib.Path(os.environ["PCL_GRASP_INSTALL_PREFIX"]).resolve()
package = pathlib.Path(pcl_grasp.__file__).resolve()
assert prefix in package.parents, f"imported {package}, not from {prefix}"
# The folder cmake --install chose is one this interpreter searches by itself when installed with
# that prefix (as /usr/local is for Debian's), so PYTHONPATH is needed only for other prefixes.
searched = [pathlib.Path(p).resolve() for p in site.getsitepackages([str(prefix)])]
assert package.parent.parent in searched, f"{package.parent.parent} is not one of {searched}"
config = pathlib.Path(pcl_grasp.default_config_path()).resolve()
assert prefix in config.parents, f"default configuration {config} is not the installed one"

# A closed cylinder 7 cm across and 20 cm tall, sampled on its side and caps: a bottle-like can.
rng = np.random.default_rng(5)
angle = rng.uniform(0, 2 * np.pi, 4000)
side = np.stack([0.035 * np.cos(angle), 0.035 * np.sin(angle), rng.uniform(0, 0.2, 4000)], 1)
radius = 0.035 * np.sqrt(rng.uniform(0, 1, 1000))
angle = rng.uniform(0, 2 * np.pi, 1000)
caps = np.stack([radius * np.cos(angle), radius * np.sin(angle),
                 np.where(np.arange(1000) % 2 == 0, 0.0, 0.2)], 1)
result = pcl_grasp.Pipeline().classify(np.concatenate([side, caps]))
assert result.label in pcl_grasp.Pipeline().classes + ["unknown"], result
assert result.input_points == 5000
print(f"python: ok ({package.parent}, {result.label})")
