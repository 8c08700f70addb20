"""Drawing helpers for Gaussian mixtures (matplotlib, no ROS)."""
import numpy as np


def ellipse_points(mean, cov, n_sigma=2.0, n=100):
    """Points of the n_sigma ellipse of a 2D Gaussian, as a (n, 2) array."""
    vals, vecs = np.linalg.eigh(np.asarray(cov, dtype=float))
    vals = np.clip(vals, 0.0, None)
    t = np.linspace(0.0, 2.0 * np.pi, n)
    circle = np.stack([np.cos(t), np.sin(t)], axis=1)
    return np.asarray(mean, dtype=float) + n_sigma * circle @ (vecs * np.sqrt(vals)).T


def draw_gaussian(ax, mean, cov, n_sigma=2.0, **style):
    pts = ellipse_points(mean, cov, n_sigma)
    return ax.plot(pts[:, 0], pts[:, 1], **style)
