# The Python package src/da_bsp_planner (plots, evaluation), installed by catkin_python_setup().
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["da_bsp_planner"], package_dir={"": "src"}))
