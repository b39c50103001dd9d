#!/usr/bin/env python3
"""Writes hand_touch.csv: a 60 kg robot standing on both feet leans forward
and back over 2 s while its right hand touches a table from t = 0.5 s to
t = 1.5 s (the right_hand.active column), for examples/stacks/hand_touch.yaml.
The wrench is the one its feet alone can carry, so every row is solvable with
the hand on, off, or ramping."""
import math

MASS, G = 60.0, 9.81
RATE_HZ, DURATION_S = 100, 2.0
TOUCH, RELEASE = 0.5, 1.5

print("t,fx,fy,fz,nx,ny,nz,right_hand.active")
for k in range(int(DURATION_S * RATE_HZ) + 1):
    t = k / RATE_HZ
    x = 0.03 + 0.06 * math.sin(math.pi * t / DURATION_S)  # centre of mass over the feet, m
    y = 0.02 * math.sin(2 * math.pi * t / DURATION_S)
    fz = MASS * G
    active = 1 if TOUCH <= t < RELEASE else 0
    print(f"{t:.2f},0,0,{fz:.6f},{fz * y:.6f},{-fz * x:.6f},0,{active}")
