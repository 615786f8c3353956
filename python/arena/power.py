"""arena.power: a vehicle's power model from its steady flights, and vehicle profiles (docs/power-model.md).

``fit`` and ``validate`` do what ``arena power fit`` and ``arena power validate`` do; flights are a flight table CSV
path, an (n, 4) or (n, 5) array [vx, vy, vz, power(, duration)] or columns (a dict or a pandas DataFrame).
"""

from ._arena import VehicleProfile, SpeedDependentPowerModel
from ._arena import power as _power

PowerValidation = _power.PowerValidation
read_flights = _power.read_flights
fit = _power.fit
fit_quadric = _power.fit_quadric
validate = _power.validate
load_vehicle = _power.load_vehicle
parse_vehicle = _power.parse_vehicle
save_vehicle = _power.save_vehicle
vehicles = _power.vehicles

__all__ = [
    "PowerValidation",
    "SpeedDependentPowerModel",
    "VehicleProfile",
    "fit",
    "fit_quadric",
    "load_vehicle",
    "parse_vehicle",
    "read_flights",
    "save_vehicle",
    "validate",
    "vehicles",
]
