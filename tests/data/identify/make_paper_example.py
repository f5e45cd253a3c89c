"""Regenerate the paper-example measurements in this folder.

They are synthetic: the stable reading of the seed paper's Eqs. 66 and 67
(s^2 terms with a plus sign, see docs/identify.md), divided by the paper's
sensitivity factors to give the voltage ratios a shaker test would record,
with 1 % magnitude and 1 degree phase noise from a seeded generator. A
coherence column is included to show the format (0.95..1, lower near the
band edges as on a real analyser).

Run from the repository root:  python tests/data/identify/make_paper_example.py
"""
from pathlib import Path

import numpy as np

HERE = Path(__file__).parent
BETA_IN, BETA_OUT, ALPHA_FORCE = 7559.0, 9960.0, 7.225e-3   # V/m, V/m, V/N (paper)


def tf(num, den, f):
    s = 2j * np.pi * f
    return np.polyval(num[::-1], s) / np.polyval(den[::-1], s)


def write(name, f, v, coherence, header_note):
    lines = [f"# {header_note}", "# synthetic: see make_paper_example.py",
             "freq_hz,mag,phase_deg,coherence"]
    for fk, vk, ck in zip(f, v, coherence):
        lines.append(f"{fk:.6g},{abs(vk):.6e},{np.angle(vk, deg=True):.4f},{ck:.4f}")
    (HERE / name).write_text("\n".join(lines) + "\n")


def main():
    rng = np.random.default_rng(66)
    f = np.geomspace(10.0, 5000.0, 120)
    coh = 1.0 - 0.05 * (np.linspace(-1, 1, f.size) ** 4)
    noise = lambda n: (1 + 0.01 * rng.standard_normal(n)) * np.exp(
        1j * np.deg2rad(rng.standard_normal(n)))
    g21_inv = tf([1.36e6, 8.726], [1.0, 1.285e-4, 1.2638e-8], f)
    write("paper_g21.csv", f, g21_inv / (BETA_IN / ALPHA_FORCE) * noise(f.size), coh,
          "V_Fout / V_in, output piston blocked (seed paper Eq. 66, Fig. 14)")
    g22 = tf([-0.42, -1.189e-3], [1.0, 1.041e-3, 4.86e-7], f)
    write("paper_g22.csv", f, g22 / (BETA_OUT / BETA_IN) * noise(f.size), coh,
          "V_in / V_out, output piston free (seed paper Eq. 67, Fig. 15)")


if __name__ == "__main__":
    main()
