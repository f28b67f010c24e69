package org.retarget.demo;

import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Skeleton;

/**
 * Where one hand of the demo should be at a given time: a hand pose is a wrist position, the unit
 * direction {@code f} from wrist to fingertip and the unit direction {@code g} of the thumb (the
 * hand's local +z), kept in the frame of the chest (Spine1) or of the head; the IK targets are the
 * wrist, the fingertip {@code wrist + 1.5 f} and the thumb tip {@code wrist + 0.5 f + 0.5 g} (the
 * demo hand's End Site offsets). Between key poses the world-space poses are blended with
 * smoothstep easing, directions normalised and re-orthogonalised.
 */
final class HandTargets {
    private static final double FINGER = 1.5;
    private static final double THUMB = 0.5;

    private final int side;
    private final int chest;
    private final int head;
    /** The rest pose in the chest frame: wrist, f, g. */
    private final double[] restLocal;

    private HandTargets(Skeleton s, int side, double[] restLocal) {
        this.side = side;
        this.chest = s.indexOf("Spine1");
        this.head = s.indexOf("Head");
        this.restLocal = restLocal;
    }

    /** The rest pose read off {@code fk}'s last result. */
    static HandTargets fromRest(Skeleton s, ForwardKinematics fk, int side) {
        String p = side > 0 ? "Left" : "Right";
        double[] x = fk.positions();
        int wrist = s.indexOf(p + "Hand");
        int tip = s.indexOf(p + "HandIndex1_End");
        int thumb = s.indexOf((side > 0 ? "LThumb" : "RThumb") + "_End");
        double[] w = point(x, wrist);
        double[] f = unit(minus(point(x, tip), w));
        double[] g = unit(minus(minus(point(x, thumb), w), scale(f, THUMB)));
        HandTargets h = new HandTargets(s, side, null);
        double[] local = new double[9];
        h.toLocal(fk, h.chest, w, f, g, local);
        return new HandTargets(s, side, local);
    }

    /** IK targets (wrist, fingertip, thumb tip; nine numbers) at {@code time} seconds. */
    double[] at(double time, ForwardKinematics fk) {
        Schedule.Segment seg = Schedule.at(time);
        double[] pose = seg.blend() == 0 ? pose(seg.from(), seg.phase(), fk)
                : blend(pose(seg.from(), 1, fk), pose(seg.to(), 0, fk), seg.blend());
        double[] w = {pose[0], pose[1], pose[2]};
        double[] f = {pose[3], pose[4], pose[5]};
        double[] g = {pose[6], pose[7], pose[8]};
        double[] out = new double[9];
        for (int a = 0; a < 3; a++) {
            out[a] = w[a];
            out[3 + a] = w[a] + FINGER * f[a];
            out[6 + a] = w[a] + THUMB * f[a] + THUMB * g[a];
        }
        return out;
    }

    private double[] pose(Schedule.Pose p, double phase, ForwardKinematics fk) {
        return switch (p) {
            case REST -> world(fk, chest, restLocal);
            case CLAP -> clap(fk, phase);
            case HEAD -> head(fk, phase);
            case ARMS_OUT -> armsOut(fk);
        };
    }

    /**
     * Palms together in front of the chest, fingers up and forward, thumbs toward the chest; {@code u}
     * in [0, 1] over the clap phase: the hands rub, sliding in opposite directions along the fingers.
     */
    private double[] clap(ForwardKinematics fk, double u) {
        double rub = 0.22 * Math.sin(Math.PI * u) * Math.sin(2 * Math.PI * 2 * u);
        double[] f = unit(new double[] {0, 1, 0.35});
        double[] w = {side * 0.12 + 0, 0.1, 3.6};
        for (int a = 0; a < 3; a++) {
            w[a] += side * rub * f[a];
        }
        double[] g = unit(new double[] {0, 0.35, -1});
        return world(fk, chest, concat(w, f, g));
    }

    /**
     * Both hands flat on the top of the head, fingertips meeting, thumbs back; {@code u} in [0, 1]
     * over the hold: the hands slide a little forward and back.
     */
    private double[] head(ForwardKinematics fk, double u) {
        double slide = 0.25 * Math.sin(Math.PI * u) * Math.sin(2 * Math.PI * u);
        double[] f = unit(new double[] {-side, 0.35, 0});
        double[] tip = {side * 0.2, 3.15, 0.05 + slide};
        double[] w = minus(tip, scale(f, FINGER));
        double[] g = {0, 0, -1};
        return world(fk, head, concat(w, f, g));
    }

    /** Arms half raised to the sides, palms down: the way down from the head, clear of the shoulders. */
    private double[] armsOut(ForwardKinematics fk) {
        double[] f = unit(new double[] {side * 0.8, -0.6, 0});
        double[] w = {side * 7.8, -1.8, 1.2};
        double[] g = {0, 0, 1};
        return world(fk, chest, concat(w, f, g));
    }

    private static double[] blend(double[] a, double[] b, double u) {
        double[] w = new double[3];
        double[] f = new double[3];
        double[] g = new double[3];
        for (int k = 0; k < 3; k++) {
            w[k] = (1 - u) * a[k] + u * b[k];
            f[k] = (1 - u) * a[3 + k] + u * b[3 + k];
            g[k] = (1 - u) * a[6 + k] + u * b[6 + k];
        }
        f = unit(f);
        g = unit(minus(g, scale(f, dot(f, g))));
        return concat(w, f, g);
    }

    /** Pose (wrist point, f and g directions) from the frame of vertex {@code v} to world. */
    private double[] world(ForwardKinematics fk, int v, double[] local) {
        double[] x = fk.positions();
        double[] r = fk.rotations();
        double[] out = new double[9];
        for (int part = 0; part < 3; part++) {
            for (int i = 0; i < 3; i++) {
                double sum = part == 0 ? x[3 * v + i] : 0;
                for (int j = 0; j < 3; j++) {
                    sum += r[9 * v + 3 * i + j] * local[3 * part + j];
                }
                out[3 * part + i] = sum;
            }
        }
        return out;
    }

    private void toLocal(ForwardKinematics fk, int v, double[] w, double[] f, double[] g, double[] out) {
        double[] x = fk.positions();
        double[] r = fk.rotations();
        double[][] parts = {minus(w, point(x, v)), f, g};
        for (int part = 0; part < 3; part++) {
            for (int j = 0; j < 3; j++) {
                double sum = 0;
                for (int i = 0; i < 3; i++) {
                    sum += r[9 * v + 3 * i + j] * parts[part][i];
                }
                out[3 * part + j] = sum;
            }
        }
    }

    private static double[] point(double[] x, int v) {
        return new double[] {x[3 * v], x[3 * v + 1], x[3 * v + 2]};
    }

    private static double[] minus(double[] a, double[] b) {
        return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }

    private static double[] scale(double[] a, double k) {
        return new double[] {a[0] * k, a[1] * k, a[2] * k};
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    private static double[] unit(double[] a) {
        double n = Math.sqrt(dot(a, a));
        return scale(a, 1 / n);
    }

    private static double[] concat(double[] w, double[] f, double[] g) {
        return new double[] {w[0], w[1], w[2], f[0], f[1], f[2], g[0], g[1], g[2]};
    }
}
