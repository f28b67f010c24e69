package org.retarget.solve;

/**
 * How the line search of {@link SpgSolver} decides that a trial point decreases the objective
 * "enough" although the objective need not fall monotonically.
 */
public enum NonMonotoneRule {
    /**
     * Grippo–Lampariello–Lucidi, as in SPG2 (Birgin, Martínez and Raydan 2000, Algorithm 2.2;
     * ACM TOMS Algorithm 813): accept {@code x + αd} when
     * {@code f(x + αd) ≤ max(last M accepted values) + γ·α·⟨g, d⟩}; otherwise backtrack with the
     * safeguarded quadratic step.
     */
    GLL,
    /**
     * Zhang–Hager (SIAM J. Optim. 14(4) 2004), as in the authors' MDjeep: accept when
     * {@code f(x + αd) ≤ C_k + γ·α·⟨g, d⟩} with the averaged reference value
     * {@code Q_{k+1} = η·Q_k + 1}, {@code C_{k+1} = (η·Q_k·C_k + f_{k+1}) / Q_{k+1}},
     * {@code Q_0 = 1}, {@code C_0 = f(x_0)}; otherwise halve α.
     */
    ZHANG_HAGER
}
