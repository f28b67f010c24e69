package org.retarget.dgp;

import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Skeleton;

/**
 * The priority-weighted raw stress σ_t of one frame (Section IV; METHOD.md §3) as a function of the
 * frame's rotation channels θ, with its analytic gradient:
 * <pre>
 *   σ_t(θ) = Σ_e π_e (‖x_a(θ) − x_b(θ)‖ − δ_e)²  +  Σ_k w_k (‖x_{u_k}(θ) − y_k‖ − d_k)²
 * </pre>
 * where x(θ) is forward kinematics on the <b>target</b> skeleton (so bone lengths are exact by
 * construction) and the terms come from a {@link FrameInstance}. Conventions are those of
 * {@link org.retarget.skeleton.ForwardKinematics}: R_j = R_c1(θ_1)·R_c2(θ_2)·… in the joint's
 * listed channel order (intrinsic), Rg_j = Rg_p·R_j, x_j = x_p + Rg_p·t_j with t_j the OFFSET whose
 * components are replaced by the joint's position channels, a root's parent being the origin with
 * identity rotation; angles in radians.
 *
 * <p>Variables: every rotation channel of every joint, the root's included, in ascending frame-row
 * column ({@link #variableColumns()}). Position channels are not variables: they are read from the
 * {@code baseRow} given to {@link #setFrame}.
 *
 * <p>Gradient in O(pairs + joints): each term adds a force c·(x_a − x_b) to a and its opposite to b,
 * c = 2π(d − δ)/d (c = 0 when d = 0, where the term is not differentiable; for an anchor the fixed
 * point takes the opposite force), then one post-order pass sums forces F_j = Σ f_m and moments
 * T_j = Σ x_m × f_m over the subtree of j, and for rotation channel k of joint j, with world axis
 * w_jk = Rg_p·R_c1⋯R_c(k−1)·e_axis(k),
 * <pre>  ∂σ/∂θ_jk = w_jk · (T_j − x_j × F_j).</pre>
 * Forward kinematics is fused into the evaluation (one cos and one sin per variable that changed
 * since the last evaluation, computed first by {@link SineCosine}; rotations kept column-major); the pair loop runs over segments of
 * one a and consecutive b (all pairs of a tree in DynDgp's order make ~50 segments for CMU's 685
 * pairs) on per-coordinate arrays, summing the force on a in registers (cost per evaluation:
 * {@code scripts/bench Stress}, docs/dgp.md). An instance holds preallocated buffers and is not
 * thread-safe.
 *
 * <p><b>World-held vertices</b> (not in the paper; {@link #Stress(Skeleton, boolean[])}): such a
 * vertex w keeps, whatever θ, the world rotation Rg_w that the {@code baseRow} of {@link #setFrame}
 * gives it by forward kinematics (not Rg_p·R_w); its position is x_p + Rg_p·t_w as for any vertex.
 * Its own channels then move nothing (their axes w_wk are 0, so is their gradient), and when an
 * ancestor turns, w's subtree only translates with x_w: its every point moves as x_w does, so what
 * w passes up as moment is x_w × (F_w + f_w), all its subtree's force acting at x_w, instead of
 * T_w + x_w × f_w. The gradient stays exact; in {@link #kinematicDiagonal} the term ends at or below
 * w likewise count at x_w for the joints above it.
 */
public final class Stress {
    private final int vertexCount;
    private final int channelCount;
    private final int[] parent;
    private final double[] offsets;
    /** Position channels: column and (vertex, axis) they replace. */
    private final int[] positionColumn;
    private final int[] positionTarget;
    private final int[] variableColumn;
    private final int[] variableAxis;
    /** Variables of vertex v are [variableStart[v], variableStart[v + 1]). */
    private final int[] variableStart;

    private final double[] translation;
    private final double[] positions;
    /** World rotation per vertex, column-major (columns 0, 1, 2 at 9v, 9v + 3, 9v + 6). */
    private final double[] rotations;
    private final double[] axes;
    private final double[] cosines;
    private final double[] sines;
    private final SineCosine trigonometry;
    /** Positions again, one array per coordinate, for the pair loop (contiguous b, hoisted range checks). */
    private final double[] positionX;
    private final double[] positionY;
    private final double[] positionZ;
    /** Force on each vertex, one array per coordinate. */
    private final double[] forceX;
    private final double[] forceY;
    private final double[] forceZ;
    private final double[] subtreeForce;
    private final double[] subtreeMoment;
    /** Per vertex, the 6 × 6 line moments (21 entries) of {@link #kinematicDiagonal} of its own term ends. */
    private final double[] lineMoments;
    /** Per vertex, the same of all the term ends strictly below it. */
    private final double[] subtreeLineMoments;
    /** Per vertex, whether it keeps the world rotation the base row gives it (class comment). */
    private final boolean[] worldHeld;
    /** Whether any vertex is world-held: only then does {@link #setFrame} run the base row's kinematics. */
    private final boolean anyWorldHeld;
    /** The world rotation of each world-held vertex, column-major as {@link #rotations}; null when none. */
    private final double[] heldRotations;
    /** The base row's kinematics, for {@link #heldRotations}; null when none. */
    private final ForwardKinematics baseKinematics;

    private int[] pairA = new int[0];
    private int[] pairB = new int[0];
    private double[] pairTarget = new double[0];
    private double[] pairPriority = new double[0];
    private int[] anchorVertex = new int[0];
    private double[] anchorPosition = new double[0];
    private double[] anchorTarget = new double[0];
    private double[] anchorPriority = new double[0];
    private boolean frameSet;
    /** The θ of the last forward kinematics, and whether its results still hold (setFrame clears it). */
    private final double[] lastTheta;
    private boolean kinematicsValid;
    /** Per vertex, whether the last forward kinematics recomputed it. */
    private final boolean[] recomputed;
    /** Per variable, its vertex. */
    private final int[] variableVertex;
    /** Per vertex, whether a variable of it differs from the last forward kinematics' (bit for bit). */
    private final boolean[] changed;
    /** The variables that differ from the last call's, their angles, cosines and sines (scratch). */
    private final int[] changedVariable;
    private final double[] changedAngle;
    private final double[] changedCosine;
    private final double[] changedSine;
    /**
     * The pairs cut into segments of equal a and consecutive b: segment s holds pairs
     * e = segmentPair[s] … + segmentLength[s] − 1 with a = segmentA[s] and b = segmentB[s] + (e − segmentPair[s]).
     * Recomputed only when setFrame gets other pair arrays (DynDgp shares them over frames).
     */
    private int[] segmentA = new int[0];
    private int[] segmentB = new int[0];
    private int[] segmentPair = new int[0];
    private int[] segmentLength = new int[0];
    private int segmentCount;

    public Stress(Skeleton target) {
        this(target, null);
    }

    /**
     * @param worldHeld per vertex of {@code target}, whether it keeps the world rotation of the base
     *     row (class comment); null: none
     */
    public Stress(Skeleton target, boolean[] worldHeld) {
        this.vertexCount = target.vertexCount();
        this.channelCount = target.channelCount();
        this.recomputed = new boolean[vertexCount];
        this.parent = new int[vertexCount];
        this.offsets = target.offsets();
        this.variableStart = new int[vertexCount + 1];
        int rotationCount = 0;
        int positionCount = 0;
        for (int v = 0; v < vertexCount; v++) {
            parent[v] = target.parent(v);
            for (int k = 0; k < target.channelCount(v); k++) {
                if (target.channel(v, k).isRotation()) {
                    rotationCount++;
                } else {
                    positionCount++;
                }
            }
        }
        this.variableColumn = new int[rotationCount];
        this.lastTheta = new double[rotationCount];
        this.variableVertex = new int[rotationCount];
        this.changed = new boolean[vertexCount];
        this.changedVariable = new int[rotationCount];
        this.changedAngle = new double[rotationCount];
        this.changedCosine = new double[rotationCount];
        this.changedSine = new double[rotationCount];
        this.variableAxis = new int[rotationCount];
        this.positionColumn = new int[positionCount];
        this.positionTarget = new int[positionCount];
        indexChannels(target);
        this.translation = offsets.clone();
        this.positions = new double[3 * vertexCount];
        this.rotations = new double[9 * vertexCount];
        this.axes = new double[3 * rotationCount];
        this.cosines = new double[rotationCount];
        this.sines = new double[rotationCount];
        this.trigonometry = new SineCosine(rotationCount);
        this.positionX = new double[vertexCount];
        this.positionY = new double[vertexCount];
        this.positionZ = new double[vertexCount];
        this.forceX = new double[vertexCount];
        this.forceY = new double[vertexCount];
        this.forceZ = new double[vertexCount];
        this.subtreeForce = new double[3 * vertexCount];
        this.subtreeMoment = new double[3 * vertexCount];
        this.lineMoments = new double[21 * vertexCount];
        this.subtreeLineMoments = new double[21 * vertexCount];
        if (worldHeld != null && worldHeld.length != vertexCount) {
            throw new IllegalArgumentException("worldHeld has " + worldHeld.length + " entries, the skeleton "
                    + vertexCount + " vertices");
        }
        this.worldHeld = worldHeld == null ? new boolean[vertexCount] : worldHeld.clone();
        boolean any = false;
        for (boolean h : this.worldHeld) {
            any |= h;
        }
        this.anyWorldHeld = any;
        this.heldRotations = any ? new double[9 * vertexCount] : null;
        this.baseKinematics = any ? new ForwardKinematics(target) : null;
    }

    /** Fills the variables' columns, axes and vertices and the position channels' columns and targets. */
    private void indexChannels(Skeleton target) {
        int r = 0;
        int q = 0;
        for (int v = 0; v < vertexCount; v++) {
            variableStart[v] = r;
            int start = target.channelStart(v);
            for (int k = 0; k < target.channelCount(v); k++) {
                Channel c = target.channel(v, k);
                if (c.isRotation()) {
                    variableColumn[r] = start + k;
                    variableAxis[r] = c.axis();
                    variableVertex[r] = v;
                    r++;
                } else {
                    positionColumn[q] = start + k;
                    positionTarget[q] = 3 * v + c.axis();
                    q++;
                }
            }
        }
        variableStart[vertexCount] = r;
    }

    /** Number of variables (rotation channels). */
    public int variableCount() {
        return variableColumn.length;
    }

    /** Frame-row columns of the variables (all rotation channels, root included), ascending; a copy. */
    public int[] variableColumns() {
        return variableColumn.clone();
    }

    /** Copies the variables out of a full frame row into {@code theta} and returns it. */
    public double[] variablesOf(double[] row, double[] theta) {
        for (int k = 0; k < variableColumn.length; k++) {
            theta[k] = row[variableColumn[k]];
        }
        return theta;
    }

    /** Writes {@code theta} into the rotation columns of {@code row} (other columns untouched); returns it. */
    public double[] writeVariables(double[] theta, double[] row) {
        for (int k = 0; k < variableColumn.length; k++) {
            row[variableColumn[k]] = theta[k];
        }
        return row;
    }

    /**
     * Sets the terms of the frame and the non-variable channels. {@code baseRow} is a full frame
     * row; only its position channels are read, and, when a vertex is world-held, the world
     * rotations its angles give those vertices (now; the array is not kept). The arrays of
     * {@code terms} are kept, not copied, and must not change afterwards (FrameInstance's contract):
     * the cut of the pairs into segments is recomputed only when {@code pairA} or {@code pairB} is
     * another array than in the previous call, so frames that share them (as {@link DynDgp}'s do)
     * cost O(1) here.
     */
    public void setFrame(FrameInstance terms, double[] baseRow) {
        if (baseRow.length != channelCount) {
            throw new IllegalArgumentException("baseRow has " + baseRow.length + " values, the skeleton "
                    + channelCount + " channels");
        }
        // pair arrays shared with the previous frame were checked then (and must not have changed)
        if (terms.pairA() != pairA) {
            checkVertices(terms.pairA(), "pairA");
        }
        if (terms.pairB() != pairB) {
            checkVertices(terms.pairB(), "pairB");
        }
        checkVertices(terms.anchorVertex(), "anchorVertex");
        int pairs = terms.pairCount();
        int anchors = terms.anchorCount();
        if (terms.pairB().length != pairs || terms.pairTarget().length != pairs
                || terms.pairPriority().length != pairs) {
            throw new IllegalArgumentException("pair arrays differ in length");
        }
        if (terms.anchorPosition().length != 3 * anchors || terms.anchorTarget().length != anchors
                || terms.anchorPriority().length != anchors) {
            throw new IllegalArgumentException("anchor arrays differ in length");
        }
        System.arraycopy(offsets, 0, translation, 0, offsets.length);
        for (int q = 0; q < positionColumn.length; q++) {
            translation[positionTarget[q]] = baseRow[positionColumn[q]];
        }
        if (anyWorldHeld) {
            // row-major in ForwardKinematics, column-major here
            double[] g = baseKinematics.compute(baseRow).rotations();
            for (int v = 0; v < vertexCount; v++) {
                if (worldHeld[v]) {
                    for (int r = 0; r < 3; r++) {
                        for (int c = 0; c < 3; c++) {
                            heldRotations[9 * v + 3 * c + r] = g[9 * v + 3 * r + c];
                        }
                    }
                }
            }
        }
        if (terms.pairA() != pairA || terms.pairB() != pairB) {
            segment(terms.pairA(), terms.pairB());
        }
        pairA = terms.pairA();
        pairB = terms.pairB();
        pairTarget = terms.pairTarget();
        pairPriority = terms.pairPriority();
        anchorVertex = terms.anchorVertex();
        anchorPosition = terms.anchorPosition();
        anchorTarget = terms.anchorTarget();
        anchorPriority = terms.anchorPriority();
        frameSet = true;
        kinematicsValid = false;
    }

    private void segment(int[] a, int[] b) {
        int m = a.length;
        segmentA = new int[m];
        segmentB = new int[m];
        segmentPair = new int[m];
        segmentLength = new int[m];
        int count = 0;
        for (int e = 0; e < m; e++) {
            int last = count - 1;
            if (count > 0 && a[e] == segmentA[last] && b[e] == segmentB[last] + segmentLength[last]) {
                segmentLength[last]++;
            } else {
                segmentA[count] = a[e];
                segmentB[count] = b[e];
                segmentPair[count] = e;
                segmentLength[count] = 1;
                count++;
            }
        }
        segmentCount = count;
    }

    private void checkVertices(int[] vertices, String name) {
        for (int v : vertices) {
            if (v < 0 || v >= vertexCount) {
                throw new IllegalArgumentException(name + " holds vertex " + v + ", the skeleton has "
                        + vertexCount);
            }
        }
    }

    /**
     * σ_t(θ), writing ∂σ/∂θ into {@code gradient}; the shape of
     * {@link org.retarget.solve.Objective} ({@code stress::valueAndGradient}).
     */
    public double valueAndGradient(double[] theta, double[] gradient) {
        if (gradient.length != variableColumn.length) {
            throw new IllegalArgumentException("gradient has " + gradient.length + " components, expected "
                    + variableColumn.length);
        }
        forwardKinematics(theta);
        final double[] x = positions;
        double value = 0;
        final double[] px = positionX;
        final double[] py = positionY;
        final double[] pz = positionZ;
        final double[] fx = forceX;
        final double[] fy = forceY;
        final double[] fz = forceZ;
        java.util.Arrays.fill(fx, 0);
        java.util.Arrays.fill(fy, 0);
        java.util.Arrays.fill(fz, 0);
        final double[] target = pairTarget;
        final double[] priority = pairPriority;
        final int[] sa = segmentA;
        final int[] sb = segmentB;
        final int[] se = segmentPair;
        final int[] sl = segmentLength;
        // Per segment (one a, consecutive b): the force on a is summed in registers (a chain of
        // read-modify-writes of f_a through memory would cost ~10 cycles per pair), and b runs over
        // a contiguous range of the per-coordinate arrays.
        for (int k = 0; k < segmentCount; k++) {
            int va = sa[k];
            double cx = px[va];
            double cy = py[va];
            double cz = pz[va];
            double sx = 0;
            double sy = 0;
            double sz = 0;
            int first = sb[k];
            int end = first + sl[k];
            int shift = se[k] - first;
            for (int vb = first; vb < end; vb++) {
                double rx = cx - px[vb];
                double ry = cy - py[vb];
                double rz = cz - pz[vb];
                double d = Math.sqrt(rx * rx + ry * ry + rz * rz);
                double residual = d - target[shift + vb];
                double pr = priority[shift + vb] * residual;
                value += pr * residual;
                double c = d > 0 ? 2 * pr / d : 0;
                rx *= c;
                ry *= c;
                rz *= c;
                sx += rx;
                sy += ry;
                sz += rz;
                fx[vb] -= rx;
                fy[vb] -= ry;
                fz[vb] -= rz;
            }
            fx[va] += sx;
            fy[va] += sy;
            fz[va] += sz;
        }
        final int[] u = anchorVertex;
        final double[] y = anchorPosition;
        final double[] at = anchorTarget;
        final double[] aw = anchorPriority;
        for (int k = 0; k < u.length; k++) {
            int iu = 3 * u[k];
            double rx = x[iu] - y[3 * k];
            double ry = x[iu + 1] - y[3 * k + 1];
            double rz = x[iu + 2] - y[3 * k + 2];
            double d2 = rx * rx + ry * ry + rz * rz;
            double c;
            if (at[k] == 0) {
                value += aw[k] * d2;
                c = 2 * aw[k];
            } else {
                double d = Math.sqrt(d2);
                double residual = d - at[k];
                double pr = aw[k] * residual;
                value += pr * residual;
                c = d > 0 ? 2 * pr / d : 0;
            }
            fx[u[k]] += c * rx;
            fy[u[k]] += c * ry;
            fz[u[k]] += c * rz;
        }
        backPropagate(gradient);
        return value;
    }

    /**
     * Post-order pass: F and T of each subtree, without the vertex's own force (whose moment about
     * the vertex is zero), then ∂σ/∂θ_jk = w_jk · (T_j − x_j × F_j); a world-held vertex's T is
     * x_j × F_j (its subtree only translates), so its own gradient is 0.
     */
    private void backPropagate(double[] gradient) {
        final double[] x = positions;
        final double[] ownX = forceX;
        final double[] ownY = forceY;
        final double[] ownZ = forceZ;
        final double[] sf = subtreeForce;
        final double[] sm = subtreeMoment;
        final double[] w = axes;
        java.util.Arrays.fill(sf, 0);
        java.util.Arrays.fill(sm, 0);
        for (int v = vertexCount - 1; v >= 0; v--) {
            int i = 3 * v;
            double px = x[i];
            double py = x[i + 1];
            double pz = x[i + 2];
            double fx = sf[i];
            double fy = sf[i + 1];
            double fz = sf[i + 2];
            double tx = sm[i];
            double ty = sm[i + 1];
            double tz = sm[i + 2];
            if (worldHeld[v]) {
                tx = py * fz - pz * fy;
                ty = pz * fx - px * fz;
                tz = px * fy - py * fx;
            }
            int first = variableStart[v];
            int end = variableStart[v + 1];
            if (first < end) {
                double mx = tx - (py * fz - pz * fy);
                double my = ty - (pz * fx - px * fz);
                double mz = tz - (px * fy - py * fx);
                for (int k = first; k < end; k++) {
                    gradient[k] = w[3 * k] * mx + w[3 * k + 1] * my + w[3 * k + 2] * mz;
                }
            }
            int p = parent[v];
            if (p >= 0) {
                double ox = ownX[v];
                double oy = ownY[v];
                double oz = ownZ[v];
                int j = 3 * p;
                sf[j] += fx + ox;
                sf[j + 1] += fy + oy;
                sf[j + 2] += fz + oz;
                sm[j] += tx + (py * oz - pz * oy);
                sm[j + 1] += ty + (pz * ox - px * oz);
                sm[j + 2] += tz + (px * oy - py * ox);
            }
        }
    }

    /** Positions and world rotations of every vertex, and the world axis of every variable. */
    private void forwardKinematics(double[] theta) {
        if (!frameSet) {
            throw new IllegalStateException("setFrame must be called before evaluating");
        }
        if (theta.length != variableColumn.length) {
            throw new IllegalArgumentException("theta has " + theta.length + " components, expected "
                    + variableColumn.length);
        }
        final double[] x = positions;
        final double[] px = positionX;
        final double[] py = positionY;
        final double[] pz = positionZ;
        final double[] rot = rotations;
        final double[] t = translation;
        final double[] w = axes;
        final int[] axis = variableAxis;
        final double[] cs = cosines;
        final double[] sn = sines;
        // a vertex whose variables, and those above it, are those of the last call keeps its results
        // (the same arithmetic on the same numbers): within a frame only the free variables change
        final boolean all = !kinematicsValid;
        final boolean[] own = changed;
        if (all) {
            trigonometry.compute(theta, theta.length, cs, sn);
        } else {
            changedTrigonometry(theta);
        }
        for (int v = 0; v < vertexCount; v++) {
            int p = parent[v];
            boolean redo = all || (p >= 0 && recomputed[p]) || own[v];
            recomputed[v] = redo;
            if (!redo) {
                continue;
            }
            double m00;
            double m10;
            double m20;
            double m01;
            double m11;
            double m21;
            double m02;
            double m12;
            double m22;
            double bx;
            double by;
            double bz;
            if (p >= 0) {
                int r = 9 * p;
                m00 = rot[r];
                m10 = rot[r + 1];
                m20 = rot[r + 2];
                m01 = rot[r + 3];
                m11 = rot[r + 4];
                m21 = rot[r + 5];
                m02 = rot[r + 6];
                m12 = rot[r + 7];
                m22 = rot[r + 8];
                bx = x[3 * p];
                by = x[3 * p + 1];
                bz = x[3 * p + 2];
            } else {
                m00 = 1;
                m10 = 0;
                m20 = 0;
                m01 = 0;
                m11 = 1;
                m21 = 0;
                m02 = 0;
                m12 = 0;
                m22 = 1;
                bx = 0;
                by = 0;
                bz = 0;
            }
            int i = 3 * v;
            double tx = t[i];
            double ty = t[i + 1];
            double tz = t[i + 2];
            double wx = bx + m00 * tx + m01 * ty + m02 * tz;
            double wy = by + m10 * tx + m11 * ty + m12 * tz;
            double wz = bz + m20 * tx + m21 * ty + m22 * tz;
            x[i] = wx;
            x[i + 1] = wy;
            x[i + 2] = wz;
            px[v] = wx;
            py[v] = wy;
            pz[v] = wz;
            if (worldHeld[v]) {
                // its own channels move nothing: axes 0, and the base row's world rotation
                java.util.Arrays.fill(w, 3 * variableStart[v], 3 * variableStart[v + 1], 0);
                System.arraycopy(heldRotations, 9 * v, rot, 9 * v, 9);
                continue;
            }
            for (int k = variableStart[v], end = variableStart[v + 1]; k < end; k++) {
                double c = cs[k];
                double s = sn[k];
                int j = 3 * k;
                switch (axis[k]) {
                    case 0 -> {
                        w[j] = m00;
                        w[j + 1] = m10;
                        w[j + 2] = m20;
                        double n0 = c * m01 + s * m02;
                        double n1 = c * m11 + s * m12;
                        double n2 = c * m21 + s * m22;
                        m02 = c * m02 - s * m01;
                        m12 = c * m12 - s * m11;
                        m22 = c * m22 - s * m21;
                        m01 = n0;
                        m11 = n1;
                        m21 = n2;
                    }
                    case 1 -> {
                        w[j] = m01;
                        w[j + 1] = m11;
                        w[j + 2] = m21;
                        double n0 = c * m00 - s * m02;
                        double n1 = c * m10 - s * m12;
                        double n2 = c * m20 - s * m22;
                        m02 = s * m00 + c * m02;
                        m12 = s * m10 + c * m12;
                        m22 = s * m20 + c * m22;
                        m00 = n0;
                        m10 = n1;
                        m20 = n2;
                    }
                    default -> {
                        w[j] = m02;
                        w[j + 1] = m12;
                        w[j + 2] = m22;
                        double n0 = c * m00 + s * m01;
                        double n1 = c * m10 + s * m11;
                        double n2 = c * m20 + s * m21;
                        m01 = c * m01 - s * m00;
                        m11 = c * m11 - s * m10;
                        m21 = c * m21 - s * m20;
                        m00 = n0;
                        m10 = n1;
                        m20 = n2;
                    }
                }
            }
            int r = 9 * v;
            rot[r] = m00;
            rot[r + 1] = m10;
            rot[r + 2] = m20;
            rot[r + 3] = m01;
            rot[r + 4] = m11;
            rot[r + 5] = m21;
            rot[r + 6] = m02;
            rot[r + 7] = m12;
            rot[r + 8] = m22;
        }
        System.arraycopy(theta, 0, lastTheta, 0, theta.length);
        kinematicsValid = true;
    }

    /**
     * Marks the vertices of the variables that differ, bit for bit, from the last forward
     * kinematics' in {@link #changed}, and computes the cosines and sines of those variables only
     * (the others' are the last call's: the same angles).
     */
    private void changedTrigonometry(double[] theta) {
        final double[] last = lastTheta;
        final boolean[] own = changed;
        final int[] vertexOf = variableVertex;
        final int[] index = changedVariable;
        final double[] angle = changedAngle;
        java.util.Arrays.fill(own, false);
        int count = 0;
        for (int k = 0; k < theta.length; k++) {
            double a = theta[k];
            if (Double.doubleToRawLongBits(a) != Double.doubleToRawLongBits(last[k])) {
                own[vertexOf[k]] = true;
                index[count] = k;
                angle[count] = a;
                count++;
            }
        }
        final double[] c = changedCosine;
        final double[] s = changedSine;
        trigonometry.compute(angle, count, c, s);
        final double[] cs = cosines;
        final double[] sn = sines;
        for (int i = 0; i < count; i++) {
            cs[index[i]] = c[i];
            sn[index[i]] = s[i];
        }
    }

    /**
     * The diagonal of the preconditioner of dgp's solver at {@code theta}: for every variable θ_jk,
     * <pre>  H_jk = Σ_terms Σ_ends m strictly below j  2π (u · (w_jk × (x_m − x_j)))²</pre>
     * — the Gauss–Newton diagonal of the terms as if each end moved alone, its partner held in
     * space (the squared columns of the ends' Jacobian, weighted): u the term's unit direction at m; an
     * anchor with target 0 contributes 2w‖w_jk × (x_m − x_j)‖². Unlike the exact Gauss–Newton
     * diagonal it counts the ends whose partner moves with them, so a joint weighs all it carries
     * (the exact one preconditioned worse: docs/dgp.md, "Solver cost"). Written into
     * {@code out}; updates {@link #positions()}.
     */
    public double[] kinematicDiagonal(double[] theta, double[] out) {
        forwardKinematics(theta);
        // With z_jk = [w; x_j × w] (the Plücker coordinates of the axis line) and v = [x_m × u; u]
        // (those of the term's line), u · (w × (x_m − x_j)) = z · v, so H_jk = z_jk' M_j z_jk with
        // M_j = Σ 2π v v' over the ends strictly below j: one 6 × 6 outer product per term, summed
        // up the tree in one post-order pass. Both ends of a pair lie on its line: one v for both.
        // Coordinates are taken relative to the first root, where the products are of the body's size.
        java.util.Arrays.fill(lineMoments, 0);
        java.util.Arrays.fill(subtreeLineMoments, 0);
        addPairLines();
        addAnchorLines();
        return diagonalUpTheTree(out);
    }

    /** Each pair's line moment, at both of its ends (kinematicDiagonal's v v', relative to the first root). */
    private void addPairLines() {
        final double[] x = positions;
        final double ox = x[0];
        final double oy = x[1];
        final double oz = x[2];
        for (int e = 0; e < pairA.length; e++) {
            int a = pairA[e];
            int b = pairB[e];
            double ax = x[3 * a] - ox;
            double ay = x[3 * a + 1] - oy;
            double az = x[3 * a + 2] - oz;
            double rx = ax - (x[3 * b] - ox);
            double ry = ay - (x[3 * b + 1] - oy);
            double rz = az - (x[3 * b + 2] - oz);
            double d = Math.sqrt(rx * rx + ry * ry + rz * rz);
            if (d > 0) {
                double inv = 1 / d;
                addLine(lineMoments, a, b, ax, ay, az, rx * inv, ry * inv, rz * inv, 2 * pairPriority[e]);
            }
        }
    }

    /** Each inter-frame term's line moment at its end (three axis lines where its target distance is 0). */
    private void addAnchorLines() {
        final double[] x = positions;
        final double ox = x[0];
        final double oy = x[1];
        final double oz = x[2];
        for (int k = 0; k < anchorVertex.length; k++) {
            int m = anchorVertex[k];
            double mx = x[3 * m] - ox;
            double my = x[3 * m + 1] - oy;
            double mz = x[3 * m + 2] - oz;
            double rx = x[3 * m] - anchorPosition[3 * k];
            double ry = x[3 * m + 1] - anchorPosition[3 * k + 1];
            double rz = x[3 * m + 2] - anchorPosition[3 * k + 2];
            double d = Math.sqrt(rx * rx + ry * ry + rz * rz);
            double weight = 2 * anchorPriority[k];
            if (anchorTarget[k] == 0 || d == 0) {
                // ‖w × r‖² = Σ_c (e_c · (w × r))²: three lines through the end, along the axes
                addLine(lineMoments, m, -1, mx, my, mz, 1, 0, 0, weight);
                addLine(lineMoments, m, -1, mx, my, mz, 0, 1, 0, weight);
                addLine(lineMoments, m, -1, mx, my, mz, 0, 0, 1, weight);
            } else {
                addLine(lineMoments, m, -1, mx, my, mz, rx / d, ry / d, rz / d, weight);
            }
        }
    }

    /** The moments summed up the tree in post-order, and each variable's z' M z into {@code out}. */
    private double[] diagonalUpTheTree(double[] out) {
        final double[] x = positions;
        final double[] own = lineMoments;
        final double[] below = subtreeLineMoments;
        final double[] w = axes;
        final double ox = x[0];
        final double oy = x[1];
        final double oz = x[2];
        for (int v = vertexCount - 1; v >= 0; v--) {
            int p = parent[v];
            double jx = x[3 * v] - ox;
            double jy = x[3 * v + 1] - oy;
            double jz = x[3 * v + 2] - oz;
            if (p >= 0 && worldHeld[v]) {
                addAtPoint(below, 21 * p, own, below, 21 * v, jx, jy, jz);
            } else if (p >= 0) {
                for (int q = 0; q < 21; q++) {
                    below[21 * p + q] += own[21 * v + q] + below[21 * v + q];
                }
            }
            for (int k = variableStart[v]; k < variableStart[v + 1]; k++) {
                double wx = w[3 * k];
                double wy = w[3 * k + 1];
                double wz = w[3 * k + 2];
                out[k] = quadraticForm(below, 21 * v, wx, wy, wz, jy * wz - jz * wy, jz * wx - jx * wz,
                        jx * wy - jy * wx);
            }
        }
        return out;
    }

    /**
     * Adds {@code weight · v v'}, v = [m × u; u] (upper triangle, row by row), at vertex a and at
     * vertex b (none when b < 0).
     */
    private static void addLine(double[] moments, int a, int b, double mx, double my, double mz, double ux, double uy,
            double uz, double weight) {
        double v0 = my * uz - mz * uy;
        double v1 = mz * ux - mx * uz;
        double v2 = mx * uy - my * ux;
        double[] v = {v0, v1, v2, ux, uy, uz};
        int q = 0;
        for (int i = 0; i < 6; i++) {
            double wi = weight * v[i];
            for (int j = i; j < 6; j++) {
                double product = wi * v[j];
                moments[21 * a + q] += product;
                if (b >= 0) {
                    moments[21 * b + q] += product;
                }
                q++;
            }
        }
    }

    /**
     * Adds to {@code to[at…]} the line moments of the ends summed in {@code own[from…]} +
     * {@code below[from…]} as if every end were at the point m (they translate with it): with S =
     * Σ weight u u' (the lower-right 3 × 3 block) and C = [m]× (C u = m × u), the 6 × 6 [C S C', C S; S C', S].
     */
    private static void addAtPoint(double[] to, int at, double[] own, double[] below, int from, double mx,
            double my, double mz) {
        double[][] sum = new double[6][6];
        int q = 0;
        for (int i = 0; i < 6; i++) {
            for (int j = i; j < 6; j++) {
                sum[i][j] = own[from + q] + below[from + q];
                sum[j][i] = sum[i][j];
                q++;
            }
        }
        double[][] c = {{0, -mz, my}, {mz, 0, -mx}, {-my, mx, 0}};
        // B = [C; I], the moments B S B'
        double[][] b = new double[6][3];
        for (int i = 0; i < 3; i++) {
            b[i] = c[i];
            b[3 + i][i] = 1;
        }
        q = at;
        for (int i = 0; i < 6; i++) {
            for (int j = i; j < 6; j++) {
                double m = 0;
                for (int r = 0; r < 3; r++) {
                    for (int s = 0; s < 3; s++) {
                        m += b[i][r] * sum[3 + r][3 + s] * b[j][s];
                    }
                }
                to[q++] += m;
            }
        }
    }

    /** z' M z for the symmetric 6 × 6 M stored as its upper triangle at {@code moments[at…]}. */
    private static double quadraticForm(double[] moments, int at, double z0, double z1, double z2, double z3,
            double z4, double z5) {
        double[] z = {z0, z1, z2, z3, z4, z5};
        double sum = 0;
        int q = at;
        for (int i = 0; i < 6; i++) {
            sum += moments[q++] * z[i] * z[i];
            for (int j = i + 1; j < 6; j++) {
                sum += 2 * moments[q++] * z[i] * z[j];
            }
        }
        return sum;
    }

    /** Vertex positions of the last evaluation, three per vertex; owned by this object. */
    public double[] positions() {
        return positions;
    }
}
