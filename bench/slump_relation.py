"""Roussel & Coussot's thin-layer stoppage relation tau_y = 225 rho g Omega^2 / (128 pi^2 R^5), shared by the
slump scripts of bench/ (each imports it from beside itself)."""
import math

G = 9.81


def radius(rho, tau, omega):
    """The relation's spread radius for a volume omega of a fluid of density rho and yield stress tau."""
    return (225 * rho * G * omega ** 2 / (128 * math.pi ** 2 * tau)) ** 0.2


def centre_height(rho, tau, r):
    """The thin layer's height at the centre, h0 = sqrt(2 tau R / (rho g))."""
    return math.sqrt(2 * tau * r / (rho * G))


def plate_volume(j, on_mould=0):
    """Omega of a run (its run.json j): mass / rho0 of the fluid kept (any lattice), less on_mould particles.
    particles.fluid and excluded.total both count from the run's start, a resumed run's too."""
    c = j["constants"]
    return (j["particles"]["fluid"] - j["excluded"]["total"] - on_mould) * c["massfluid"] / c["rho0"]
