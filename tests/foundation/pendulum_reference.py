"""Independent reference for examples/c-simulator: the pendulum integrated
in Python with the same scheme, and the robustness of always (theta >= -0.8)
over the episode. Prints the robustness for (theta0, damping, substeps)."""
import math
import sys

theta0, damping, substeps = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
theta, omega, h = theta0, 0.0, 0.05 / substeps
rho = theta + 0.8
for _ in range(100):
    for _ in range(substeps):
        omega += h * (-9.81 * math.sin(theta) - damping * omega)
        theta += h * omega
    rho = min(rho, theta + 0.8)
print(repr(rho))
