package org.retarget.bench;

import java.util.List;
import java.util.Locale;
import java.util.Random;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisAngleSequence;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisSequence;
import org.apache.commons.geometry.euclidean.threed.rotation.QuaternionRotation;
import org.retarget.pipeline.SmoothingKernels;

/**
 * {@code scripts/bench Quaternion}: what {@code DeviationSmoothing} does per joint and frame — two
 * Euler triples (ZXY) to quaternions and the deviation conj(q1)·q2 — with its hand-written Hamilton
 * products against Commons Geometry's {@code QuaternionRotation}; median time per 100,000 frames,
 * and the largest difference of the deviation's components between the two.
 */
public final class QuaternionBenchmark {
    private QuaternionBenchmark() {
    }

    public static void main(String[] args) {
        Bench bench = Bench.fromArgs(args.length == 0 ? new String[] {"--warmup", "10", "--rounds", "21"} : args);
        int n = 100_000;
        Random random = new Random(1);
        double[][] a = new double[n][3];
        double[][] b = new double[n][3];
        for (int i = 0; i < n; i++) {
            for (int k = 0; k < 3; k++) {
                a[i][k] = (random.nextDouble() - 0.5) * 2 * Math.PI;
                b[i][k] = a[i][k] + (random.nextDouble() - 0.5) * 0.2;
            }
        }
        int[] axes = {2, 0, 1};
        double[][] hand = new double[n][4];
        double[][] commons = new double[n][4];
        List<Bench.Result> r = bench.run(List.of(
                Bench.task("hand-written", 0, () -> {
                    double[] q1 = new double[4];
                    double[] q2 = new double[4];
                    double s = 0;
                    for (int i = 0; i < n; i++) {
                        SmoothingKernels.eulerQuaternion(a[i], axes, q1);
                        SmoothingKernels.eulerQuaternion(b[i], axes, q2);
                        double[] d = hand[i];
                        // conj(q1) · q2
                        d[0] = q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3];
                        d[1] = q1[0] * q2[1] - q1[1] * q2[0] - q1[2] * q2[3] + q1[3] * q2[2];
                        d[2] = q1[0] * q2[2] + q1[1] * q2[3] - q1[2] * q2[0] - q1[3] * q2[1];
                        d[3] = q1[0] * q2[3] - q1[1] * q2[2] + q1[2] * q2[1] - q1[3] * q2[0];
                        s += d[0];
                    }
                    return (long) s;
                }),
                Bench.task("Commons Geometry", 0, () -> {
                    double s = 0;
                    for (int i = 0; i < n; i++) {
                        QuaternionRotation q1 = QuaternionRotation.fromAxisAngleSequence(
                                AxisAngleSequence.createRelative(AxisSequence.ZXY, a[i][0], a[i][1], a[i][2]));
                        QuaternionRotation q2 = QuaternionRotation.fromAxisAngleSequence(
                                AxisAngleSequence.createRelative(AxisSequence.ZXY, b[i][0], b[i][1], b[i][2]));
                        QuaternionRotation d = q1.inverse().multiply(q2);
                        var q = d.getQuaternion();
                        commons[i][0] = q.getW();
                        commons[i][1] = q.getX();
                        commons[i][2] = q.getY();
                        commons[i][3] = q.getZ();
                        s += q.getW();
                    }
                    return (long) s;
                })));
        double worst = 0;
        for (int i = 0; i < n; i++) {
            // the same rotation up to the sign of the quaternion
            double sign = Math.signum(hand[i][0] * commons[i][0] + hand[i][1] * commons[i][1]
                    + hand[i][2] * commons[i][2] + hand[i][3] * commons[i][3]);
            for (int k = 0; k < 4; k++) {
                worst = Math.max(worst, Math.abs(hand[i][k] - sign * commons[i][k]));
            }
        }
        for (Bench.Result x : r) {
            System.out.printf(Locale.ROOT, "%-18s %8.2f ms per %d frames (%.1f ns per frame)%n", x.name(),
                    x.medianNanos() / 1e6, n, x.medianNanos() / n);
        }
        System.out.printf(Locale.ROOT, "Commons / hand-written: %.2fx the time; largest component difference %.1e%n",
                r.get(1).medianNanos() / r.get(0).medianNanos(), worst);
    }
}
