package org.retarget.pipeline;

import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The channel angles of the world-held joints ({@link EditReach}) in a solved row: joint j keeps the
 * transfer's world rotation Rg̃_j, so its local rotation is R_j = Rg_p⁻¹ · Rg̃_j with Rg_p its
 * parent's world rotation in the solved row, written as the Tait–Bryan triple in j's channel order
 * ({@link DeviationSmoothing#taitBryanAngles}) nearest the transfer's angles (no 2π jumps). Written
 * after the solve, again after the smoothing (which blends each joint's deviation on its own, and
 * so would turn a held limb with its trunk's smoothed correction) and at every row the floors
 * try; the writer then works on channel rows as for any joint. No world-held joint lies below
 * another ({@link EditReach#worldHeldJoints}), so one pass of forward kinematics over the solved row
 * gives every parent's rotation. Holds buffers; not thread-safe.
 */
final class WorldHeldAngles {
    private final int[] joints;
    private final int[] parents;
    private final int[][] columns;
    private final int[][] axes;
    private final ForwardKinematics solvedKinematics;
    private final ForwardKinematics transferKinematics;
    private final double[] local = new double[9];
    private final double[] row;
    private final double[] transferRow;
    /** The chest held near contacts (null: none), derived before the world-held joints. */
    private final ContactHold hold;

    private WorldHeldAngles(Skeleton target, int[] joints, ContactHold hold) {
        this.joints = joints;
        this.hold = hold;
        this.parents = new int[joints.length];
        this.columns = new int[joints.length][];
        this.axes = new int[joints.length][3];
        for (int i = 0; i < joints.length; i++) {
            int j = joints[i];
            parents[i] = target.parent(j);
            columns[i] = DeviationSmoothing.rotationColumns(target, j);
            String order = DeviationSmoothing.order(target, j).name();
            for (int k = 0; k < 3; k++) {
                axes[i][k] = order.charAt(k) - 'X';
            }
        }
        this.solvedKinematics = new ForwardKinematics(target);
        this.transferKinematics = new ForwardKinematics(target);
        this.row = new double[target.channelCount()];
        this.transferRow = new double[row.length];
    }

    /**
     * For the joints {@code worldHeld} marks (each with a parent and three distinct rotation axes)
     * and the chest {@code hold} (null: none); null when no joint is world-held.
     */
    static WorldHeldAngles of(Skeleton target, boolean[] worldHeld, ContactHold hold) {
        int[] joints = java.util.stream.IntStream.range(0, worldHeld.length).filter(v -> worldHeld[v]).toArray();
        return joints.length == 0 ? null : new WorldHeldAngles(target, joints, hold);
    }

    /** Whether it holds the chest near contacts ({@link ContactHold}). */
    boolean holdsChest() {
        return hold != null;
    }

    /**
     * Frame {@code t} of {@code rows} (frame rows one after another) after the smoothing: the chest
     * hold's targets taken from it ({@link #solved}: the rows as solved are not held when they are
     * smoothed), so that the hold blends the smoothed chest toward the transfer's once.
     */
    void smoothed(double[] rows, int t, Motion transfer) {
        int at = t * row.length;
        System.arraycopy(rows, at, row, 0, row.length);
        solved(row, transfer.copyFrame(t, transferRow), t);
        System.arraycopy(row, 0, rows, at, row.length);
    }

    /**
     * Frame {@code t}'s row as solved: the chest hold's targets taken from it ({@link ContactHold#solved}),
     * then {@link #write(double[], double[], int, double)}.
     */
    void solved(double[] row, double[] transferRow, int t) {
        if (hold != null) {
            hold.solved(row, transferRow, t, solvedKinematics, transferKinematics);
        }
        writeHeld(row, transferRow);
    }

    /**
     * Writes into {@code row} (frame {@code t}'s channel row) the chest hold's angles, moved the
     * fraction {@code towardTransfer} on to the transfer's ({@link ContactHold#write}), then each
     * world-held joint's angles that give it the world rotation it has in {@code transferRow}; the
     * other channels are left.
     */
    void write(double[] row, double[] transferRow, int t, double towardTransfer) {
        if (hold != null) {
            hold.write(row, transferRow, t, towardTransfer, solvedKinematics, transferKinematics);
        }
        writeHeld(row, transferRow);
    }

    void writeTops(double[] row, double[] transferRow) {
        writeHeld(row, transferRow);
    }

    private void writeHeld(double[] row, double[] transferRow) {
        double[] held = transferKinematics.compute(transferRow).rotations();
        double[] solved = solvedKinematics.compute(row).rotations();
        for (int i = 0; i < joints.length; i++) {
            PoseTransfer.multiplyTransposedLeft(solved, 9 * parents[i], held, 9 * joints[i], local, 0);
            DeviationSmoothing.writeNearestTriple(PoseTransfer.quaternion(local), axes[i], columns[i], transferRow, row);
        }
    }
}
