#!/usr/bin/python3
"""Near-minimax polynomial coefficients for the fixed-point sin/cos (firmware/num/fixed_math.hpp).

On r in [-pi/4, pi/4] with z = r^2:  sin r = r + r^3 P(z) (P of degree 3, terms r^3..r^9) and
cos r = 1 + z Q(z) (Q of degree 4, terms r^2..r^10). Fitted by least squares on Chebyshev nodes,
which is within a small factor of minimax; prints the coefficients in Q1.31 (highest degree first)
and the approximation error in double.
"""
import numpy as np

a = np.pi / 4
n = 4000
k = np.arange(n)
r = a * np.cos((2 * k + 1) * np.pi / (2 * n))
r = r[np.abs(r) > 1e-3]
z = r * r
p = np.polyfit(z, (np.sin(r) - r) / r**3, 3)
q = np.polyfit(z, (np.cos(r) - 1) / z, 4)
rr = np.linspace(-a, a, 400001)
zz = rr * rr
print("sin error", np.max(np.abs(rr + rr**3 * np.polyval(p, zz) - np.sin(rr))))
print("cos error", np.max(np.abs(1 + zz * np.polyval(q, zz) - np.cos(rr))))
print("P (Q1.31):", [int(round(c * 2**31)) for c in p])
print("Q (Q1.31):", [int(round(c * 2**31)) for c in q])
