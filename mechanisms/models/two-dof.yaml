# The 2-DOF planar mechanism of Fig. 3.14, Eq. (3.38) (book Sect. 3.5.3).
name: two-dof
description: >
  Two-degree-of-freedom planar linkage of Sect. 3.5.3 (Fig. 3.14), Eq. (3.38): link angles thA,
  thB, thC, thD, thE, thG (radians, from the X axis) and the position (x, y) of point G; 6
  equations in 8 unknowns, mobility 2. Inputs: the joint angles at A and E; outputs: (x, y).
  Coefficients read from the damaged print (method.md 2.6.3): the coefficient of thC is taken as
  kC = 2/3 (confirmed by the 8 RPM singularities it yields, checks/twodof_rpm.py) and that of
  thE as kE = 3 (it could have lost a radical; the singularity counts are the same with
  sqrt(3)); minus signs placed where the print shows gaps. Expected: no IIM singularities; 8 RPM
  configurations (thA = +-60 deg, thB = thD = +-120 deg, thC in {thD, thD + 180 deg}) projecting
  onto 4 points of (x, y, thA). Angle ranges [-pi, pi] and (x, y) ranges [-3, 3] (|x|, |y| <= 2
  + kC) chosen here. Seed: thA = 1.2, thE = 2.0 and the assembly solved from them.
constants: {kC: "2/3", kE: 3}
variables: {thA: [-pi, pi], thB: [-pi, pi], thC: [-pi, pi], thD: [-pi, pi], thE: [-pi, pi],
            thG: [-pi, pi], x: [-3, 3], y: [-3, 3]}
equations:
  - cos(thA) + cos(thB) - 2*cos(thD) - 1 = 0
  - sin(thA) + sin(thB) - 2*sin(thD) = 0
  - 2*cos(thD) + kC*cos(thC) + 2*cos(thG) - kE*cos(thE) - 1 = 0
  - 2*sin(thD) + kC*sin(thC) + 2*sin(thG) - kE*sin(thE) = 0
  - x + 2*cos(thD) + kC*cos(thC) = 0
  - y + 2*sin(thD) + kC*sin(thC) = 0
inputs: [thA, thE]
outputs: [x, y]
seed: {thA: 1.2, thB: 2.8727, thC: 2.1889, thD: 2.4995, thE: 2.0, thG: 0.5160, x: 1.9880, y: -1.7411}
