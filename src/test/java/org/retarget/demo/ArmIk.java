package org.retarget.demo;

import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.ArrayRealVector;
import org.apache.commons.math3.linear.LUDecomposition;
import org.apache.commons.math3.linear.RealMatrix;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Skeleton;

/**
 * A small inverse kinematics for one arm of the demo skeleton: damped least squares over forward
 * kinematics, {@code Δθ = W Jᵀ (J W Jᵀ + λ² I)⁻¹ r}, with the Jacobian {@code J} of the wrist,
 * fingertip and thumb-tip positions by central differences, {@code r} the target minus the current
 * positions, {@code W} per-angle weights (the clavicle moves little) and {@code λ = 0.05} units.
 * Variables: LeftShoulder Z and Y, LeftArm Z, Y and X, the elbow as a hinge (LeftForeArm Y, from
 * straight to 160° bent), LeftHand Z, Y and X; mirrored on the right. Angles in radians.
 */
final class ArmIk {
    private static final double LAMBDA = 0.05;
    private static final double STEP = 1e-6;
    private static final int MAX_ITERATIONS = 300;
    private static final double THUMB_WEIGHT = 0.5;

    private final ForwardKinematics fk;
    private final int[] columns;
    private final double[] weights;
    private final double[] lower;
    private final double[] upper;
    private final int[] effectors;
    private double worstResidual;

    ArmIk(Skeleton s, int side) {
        this.fk = new ForwardKinematics(s);
        String p = side > 0 ? "Left" : "Right";
        int shoulder = s.channelStart(s.indexOf(p + "Shoulder"));
        int arm = s.channelStart(s.indexOf(p + "Arm"));
        int foreArm = s.channelStart(s.indexOf(p + "ForeArm"));
        int hand = s.channelStart(s.indexOf(p + "Hand"));
        columns = new int[] {shoulder, shoulder + 1, arm, arm + 1, arm + 2, foreArm + 1, hand, hand + 1, hand + 2};
        weights = new double[] {0.15, 0.15, 1, 1, 1, 1, 0.7, 0.7, 0.7};
        double bent = Math.toRadians(160);
        double inf = Double.POSITIVE_INFINITY;
        lower = new double[] {-inf, -inf, -inf, -inf, -inf, side > 0 ? -bent : 0, -inf, -inf, -inf};
        upper = new double[] {inf, inf, inf, inf, inf, side > 0 ? 0 : bent, inf, inf, inf};
        effectors = new int[] {s.indexOf(p + "Hand"), s.indexOf(p + "HandIndex1_End"),
            s.indexOf((side > 0 ? "LThumb" : "RThumb") + "_End")};
    }

    /** This arm's angles in {@code row}, in variable order. */
    double[] angles(double[] row) {
        double[] a = new double[columns.length];
        for (int k = 0; k < a.length; k++) {
            a[k] = row[columns[k]];
        }
        return a;
    }

    /** Writes angles in variable order into {@code row}. */
    void setAngles(double[] row, double[] angles) {
        for (int k = 0; k < angles.length; k++) {
            row[columns[k]] = angles[k];
        }
    }

    /**
     * Moves this arm's angles in {@code row} so the effectors reach {@code targets} (nine numbers);
     * the redundant freedom (elbow swivel, clavicle) is pulled toward {@code reference} (angles in
     * variable order) by a null-space step {@code (I − J⁺J)·½(reference − θ)}.
     */
    void solve(double[] row, double[] targets, double[] reference) {
        int m = columns.length;
        double[] r = new double[9];
        double[][] jac = new double[9][m];
        for (int it = 0; it < MAX_ITERATIONS; it++) {
            residual(row, targets, r);
            for (int k = 0; k < m; k++) {
                double keep = row[columns[k]];
                double[] plus = new double[9];
                double[] minus = new double[9];
                row[columns[k]] = keep + STEP;
                residual(row, targets, plus);
                row[columns[k]] = keep - STEP;
                residual(row, targets, minus);
                row[columns[k]] = keep;
                for (int i = 0; i < 9; i++) {
                    jac[i][k] = (minus[i] - plus[i]) / (2 * STEP); // d(position)/dθ = −d(r)/dθ
                }
            }
            RealMatrix j = new Array2DRowRealMatrix(jac, false);
            RealMatrix jw = j.copy();
            for (int k = 0; k < m; k++) {
                for (int i = 0; i < 9; i++) {
                    jw.multiplyEntry(i, k, weights[k]);
                }
            }
            RealMatrix a = jw.multiply(j.transpose());
            for (int i = 0; i < 9; i++) {
                a.addToEntry(i, i, LAMBDA * LAMBDA);
            }
            var solver = new LUDecomposition(a).getSolver();
            double[] y = solver.solve(new ArrayRealVector(r, false)).toArray();
            double[] step = jw.transpose().operate(y);
            double[] z = new double[m];
            for (int k = 0; k < m; k++) {
                z[k] = 0.5 * (reference[k] - row[columns[k]]);
            }
            double[] jz = j.operate(z);
            double[] back = jw.transpose().operate(solver.solve(new ArrayRealVector(jz, false)).toArray());
            for (int k = 0; k < m; k++) {
                step[k] += z[k] - back[k];
            }
            double largest = 0;
            for (int k = 0; k < m; k++) {
                int c = columns[k];
                double before = row[c];
                row[c] = Math.max(lower[k], Math.min(upper[k], row[c] + step[k]));
                largest = Math.max(largest, Math.abs(row[c] - before));
            }
            if (largest < 1e-10) {
                break;
            }
        }
        worstResidual = Math.max(worstResidual, Math.sqrt(residualSquares(row, targets)));
    }

    /** The largest remaining (weighted) effector error after any {@link #solve}, in units. */
    double worstResidual() {
        return worstResidual;
    }

    private double residualSquares(double[] row, double[] targets) {
        double[] r = new double[9];
        residual(row, targets, r);
        double sum = 0;
        for (double v : r) {
            sum += v * v;
        }
        return sum;
    }

    /** {@code r = target − position} per effector (thumb rows weighted); returns ‖r‖. */
    private double residual(double[] row, double[] targets, double[] r) {
        double[] x = fk.compute(row).positions();
        double sum = 0;
        for (int e = 0; e < 3; e++) {
            double w = e == 2 ? THUMB_WEIGHT : 1;
            for (int a = 0; a < 3; a++) {
                r[3 * e + a] = w * (targets[3 * e + a] - x[3 * effectors[e] + a]);
                sum += r[3 * e + a] * r[3 * e + a];
            }
        }
        return Math.sqrt(sum);
    }
}
