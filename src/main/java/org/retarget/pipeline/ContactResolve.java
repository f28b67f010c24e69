package org.retarget.pipeline;

import java.util.Arrays;
import java.util.function.Supplier;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The smoothing never undoes the contacts the solve kept (not in the paper). Smoothing blends the
 * correction over neighbouring frames; where the source's hands meet for a few frames only (the
 * distance dipping within Δ and out again), the blend takes in frames whose correction keeps other
 * distances, and the hands of the smoothed frame end apart. So where the source has a pair between
 * two contact parts within Δ ({@link ContactHold.ContactFrames#touching}) and the smoothed frame's
 * hands' contact error E ({@link ContactHold.ContactFrames#error}: the wrists, each fingertip with
 * the head top) is above the solved frame's by more than {@value #LIFT} Δ, the smoothed row is
 * re-solved and blended in ({@link BlendedResolve}: moved along the geodesic to the row re-solved
 * from it by n_t, the spread of whether the source's hands touch), as the clip floor's rows near
 * contact are. Frames come in order; the rows before the re-solve are kept ({@link #unresolved})
 * for a clip whose residual is then above the transfer's: the floor starts from them (it re-solves
 * its rows near contact itself), and where it finds them at most the transfer's it leaves them so,
 * without the re-solve. Those rows are the smoothed ones before {@link TransferFloor}, so there a
 * frame may end above its transfer frame's error (the clip not).
 */
final class ContactResolve {
    /** The least rise of the hands' contact error, in Δ, that the smoothing must cause for a re-solve. */
    static final double LIFT = 0.01;

    private final Motion transfer;
    private final ContactHold.ContactFrames contact;
    /** n_t. */
    private final double[] spread;
    private final BlendedResolve resolve;
    private final int channels;
    private final ForwardKinematics fk;
    private final double[] row;
    private final double[] solvedRow;
    private final double[] transferRow;
    /** Per frame re-solved its row before (null elsewhere). */
    private final double[][] before;
    private int next;

    private ContactResolve(Skeleton target, Motion transfer, ContactHold.ContactFrames contact, double[] spread,
            Supplier<FloorSolves> solves) {
        this.transfer = transfer;
        this.contact = contact;
        this.spread = spread;
        this.resolve = new BlendedResolve(target, solves, spread);
        this.channels = target.channelCount();
        this.fk = new ForwardKinematics(target);
        this.row = new double[channels];
        this.solvedRow = new double[channels];
        this.transferRow = new double[channels];
        this.before = new double[spread.length][];
    }

    /**
     * The re-solve of a clip of {@code source} on {@code target} (one tree) against {@code transfer},
     * with the source's contact pairs {@code contact} (null: none) and the floor's solves
     * {@code solves} (asked for at the first re-solve); null where no frame of the source touches.
     */
    static ContactResolve of(Skeleton target, Motion source, Motion transfer, ContactHold.ContactFrames contact,
            Supplier<FloorSolves> solves) {
        ContactHold.NearContact near = contact != null ? contact.nearContact(source) : null;
        return near != null && near.any() ? new ContactResolve(target, transfer, contact, near.spread(), solves) : null;
    }

    /** n_t, the spread of whether the source's hands touch ({@link ContactHold.NearContact#spread}); not to be changed. */
    double[] spread() {
        return spread;
    }

    /**
     * Frame {@code t} of {@code out} as smoothed (changed in place), {@code solved} the rows as
     * solved, the source's positions at t − 1 and t and the transfer's at t; every frame t = 0, 1, …
     * in order, then {@link #finished}.
     */
    void smoothed(int t, double[] out, double[] solved, double[] previousSource, double[] source,
            double[] transferPositions) {
        if (t != next) {
            throw new IllegalStateException("frame " + t + " out of order, expected " + next);
        }
        System.arraycopy(out, t * channels, row, 0, channels);
        boolean lifted = false;
        if (spread[t] > 0) {
            System.arraycopy(solved, t * channels, solvedRow, 0, channels);
            double smoothedError = contact.error(source, fk.compute(row).positions());
            lifted = smoothedError > contact.error(source, fk.compute(solvedRow).positions()) + LIFT * contact.delta();
        }
        if (!lifted) {
            resolve.skip(t);
            return;
        }
        transfer.copyFrame(t, transferRow);
        double[] moved = resolve.moved(t, previousSource, source, row, transferRow, transferPositions);
        before[t] = row.clone();
        System.arraycopy(moved, 0, out, t * channels, channels);
    }

    /** Frame {@code t}'s row of {@code out} is final (the next frame's re-solve is tied to its positions). */
    void finished(int t, double[] out) {
        next = t + 1;
        if (next < spread.length && spread[next] > 0) {
            resolve.follows(Arrays.copyOfRange(out, t * channels, (t + 1) * channels));
        }
    }

    /** {@code out} with each re-solved frame's row as before the re-solve (a copy), or null where none was. */
    double[] unresolved(double[] out) {
        double[] rows = null;
        for (int t = 0; t < before.length; t++) {
            if (before[t] != null) {
                rows = rows != null ? rows : out.clone();
                System.arraycopy(before[t], 0, rows, t * channels, channels);
            }
        }
        return rows;
    }
}
