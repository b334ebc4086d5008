# Installs the pure-Python part of pick_executive (src/pick_executive: the experiment runner's report maths and
# figures). Used by catkin_python_setup() in CMakeLists.txt; do not run it directly.
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["pick_executive"], package_dir={"": "src"}))
