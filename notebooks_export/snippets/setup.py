import json
import pandas as pd
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from IPython.display import Image, display
REPORT = {REPORT}
# This notebook's own figures folder, so that notebooks side by side never overwrite each other's.
import os
FIGURES = {FIGURES}
os.makedirs(FIGURES, exist_ok=True)
