# Sinusoidal surface, the first planning example of ch. 5 (book Sect. 5.4, Fig. 5.6).
name: sinusoid
description: >
  Sinusoidal C-space of Sect. 5.4 (Fig. 5.6): q1 - alpha*cos(beta*(q2^2 + q3^2)) = 0 with alpha
  = 0.5 and beta = 0.25; 1 equation in 3 unknowns, mobility 2. q1 and q2 are actuated (inputs),
  q3 is passive; there are no outputs. Forward singularities (det Phi_y =
  2*alpha*beta*q3*sin(beta*(q2^2 + q3^2)) = 0): the curve q3 = 0 and the rings beta*(q2^2 +
  q3^2) = k*pi. The book's goal query is printed (0, 4.33, 0.38) and its start is lost; the CUIK
  Suite version of the example uses q_s = (0, -4.325, -0.378) and q_g = (0, 4.325, -0.378), on
  q2^2 + q3^2 = 6*pi. Ranges chosen here: q1 in [-1, 1] (|q1| <= alpha); q2 and q3 in [-5, 5],
  which contains both queries, the whole ring k = 1 (radius 2*sqrt(pi) = 3.545) and, but for its
  outermost 0.013, the band between the rings k = 1 and k = 2 (radius 5.013) in which both
  queries lie. Seed: q_s, with q1 recomputed to 4 decimals.
constants: {alpha: 0.5, beta: 0.25}
variables: {q1: [-1, 1], q2: [-5, 5], q3: [-5, 5]}
equations:
  - q1 - alpha*cos(beta*(q2^2 + q3^2)) = 0
inputs: [q1, q2]
seed: {q1: -0.0001, q2: -4.325, q3: -0.378}
