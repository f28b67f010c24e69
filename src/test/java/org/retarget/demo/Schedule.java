package org.retarget.demo;

/**
 * The demo's time line: key poses of the hands and the blends between them, in seconds.
 * <pre>
 * 0.0–0.4 rest · 0.4–1.2 to the chest · 1.2–2.4 palms together, rubbing · 2.4–3.1 up to the head ·
 * 3.1–3.9 hands on the head, sliding · 3.9–4.3 out to the sides · 4.3–4.7 down · 4.7–5.0 rest
 * </pre>
 */
final class Schedule {
    /** Key poses of the hands. */
    enum Pose { REST, CLAP, HEAD, ARMS_OUT }

    /**
     * Where the time line is: blending {@code from} into {@code to} by {@code blend} (eased; 0 means
     * holding {@code from}), and during a hold the {@code phase} in [0, 1] of it.
     */
    record Segment(Pose from, Pose to, double blend, double phase) {
    }

    static final double[] TIMES = {0.4, 1.2, 2.4, 3.1, 3.9, 4.3, 4.7};
    private static final Pose[] SEQUENCE = {Pose.REST, Pose.CLAP, Pose.CLAP, Pose.HEAD, Pose.HEAD,
        Pose.ARMS_OUT, Pose.REST};

    private Schedule() {
    }

    static Segment at(double time) {
        if (time < TIMES[0]) {
            return new Segment(Pose.REST, Pose.REST, 0, 0);
        }
        for (int k = 0; k + 1 < TIMES.length; k++) {
            if (time < TIMES[k + 1]) {
                double u = (time - TIMES[k]) / (TIMES[k + 1] - TIMES[k]);
                Pose a = SEQUENCE[k];
                Pose b = SEQUENCE[k + 1];
                return a == b ? new Segment(a, b, 0, u) : new Segment(a, b, ease(u), 0);
            }
        }
        return new Segment(Pose.REST, Pose.REST, 0, 0);
    }

    /** Smoothstep easing on [0, 1]. */
    static double ease(double u) {
        double x = Math.max(0, Math.min(1, u));
        return x * x * (3 - 2 * x);
    }
}
