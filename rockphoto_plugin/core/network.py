"""The photogrammetric network: cameras, photos, targets, image observations,
scale bars and control, held as index arrays for the solver."""
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from .camera_model import Camera


@dataclass
class ScaleBar:
    """A calibrated distance between two targets (seed 3.4.1–3.4.5)."""
    start: int
    end: int
    length_m: float
    sigma_m: float


@dataclass
class Network:
    cameras: List[Camera]
    image_names: List[str]
    image_camera: np.ndarray                 # (n_images,) camera index
    target_names: List[str]
    obs_image: np.ndarray                    # (n_obs,) image index
    obs_target: np.ndarray                   # (n_obs,) target index
    obs_px: np.ndarray                       # (n_obs, 2) col, row in pixels
    obs_sigma_px: np.ndarray                 # (n_obs,)
    image_epoch: List[Optional[str]] = field(default_factory=list)
    image_path: List[Optional[str]] = field(default_factory=list)
    scalebars: List[ScaleBar] = field(default_factory=list)
    control_target: np.ndarray = field(default_factory=lambda: np.zeros(0, int))
    control_xyz: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    control_sigma: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    read_warnings: List[str] = field(default_factory=list)       # said while reading
    rejected_scalebars: List[dict] = field(default_factory=list)  # found wrong, left out

    @property
    def n_images(self):
        return len(self.image_names)

    @property
    def n_targets(self):
        return len(self.target_names)

    @property
    def n_obs(self):
        return len(self.obs_image)

    def obs_camera(self):
        return self.image_camera[self.obs_image]

    def obs_image_mm(self):
        """Observations converted to image millimetres (origin at the image
        centre, y up) with their sigma in mm."""
        xy = np.empty((self.n_obs, 2))
        sig = np.empty(self.n_obs)
        cams = self.obs_camera()
        for k, cam in enumerate(self.cameras):
            sel = cams == k
            xy[sel, 0], xy[sel, 1] = cam.pixel_to_image(self.obs_px[sel, 0], self.obs_px[sel, 1])
            sig[sel] = self.obs_sigma_px[sel] * cam.pixel_size_mm
        return xy, sig

    def subset(self, keep):
        """A copy holding only the observations where ``keep`` is true."""
        keep = np.asarray(keep, bool)
        net = Network(**{k: getattr(self, k) for k in self.__dataclass_fields__})
        net.obs_image = self.obs_image[keep]
        net.obs_target = self.obs_target[keep]
        net.obs_px = self.obs_px[keep]
        net.obs_sigma_px = self.obs_sigma_px[keep]
        return net

    def epoch(self):
        """The survey's epoch: the latest photo time, when photos give one."""
        dates = sorted(e for e in self.image_epoch if e)
        return dates[-1] if dates else None
