package org.retarget.represent;

import org.retarget.skeleton.Skeleton;

/**
 * Degrees of freedom of the three motion representations of Sections II–III, counted as the paper
 * counts them: V = the joints plus the fictive root v0 (End Sites carry no channels and are not
 * counted; on a CMU skeleton of 31 joints |V| = 32), x: 3|V|, ρ: 3(|V| − 1),
 * ρ′: 3(|R| − 1) + 2(|V| − |R|) with v0 ∈ R.
 *
 * <p>R (vertices with fewer than three ancestors) depends on two readings: whether v0 counts as an
 * ancestor (the paper's wording admits both; on CMU 66 if it does, 69 if not) and the
 * {@link AncestorRule} (zero-length bones walked past or not). Our representation excludes v0
 * ({@link #rhoPrime}); {@link #rhoPrimeWithRootAncestor} is the other reading.
 * {@link #rhoPrimeAllVertices} counts on every vertex of G including End Sites, as
 * {@code retarget represent} writes them (End Sites outside R bring 2 each).
 *
 * @param joints                   number of BVH joints (|V| − 1)
 * @param x                        3|V|
 * @param rho                      3(|V| − 1)
 * @param jointsInR                joints in R, v0 not an ancestor
 * @param rhoPrime                 3(|R| − 1) + 2(|V| − |R|), v0 not an ancestor
 * @param jointsInRWithRootAncestor joints in R when v0 counts as an ancestor
 * @param rhoPrimeWithRootAncestor the same count when v0 counts as an ancestor
 * @param rhoPrimeAllVertices      ρ′ over joints and End Sites, v0 not an ancestor
 * @param rule                     the ancestor rule used
 */
public record DegreesOfFreedom(int joints, int x, int rho, int jointsInR, int rhoPrime,
        int jointsInRWithRootAncestor, int rhoPrimeWithRootAncestor, int rhoPrimeAllVertices, AncestorRule rule) {

    /** The counts for {@code skeleton} under {@code rule}. */
    public static DegreesOfFreedom of(Skeleton skeleton, AncestorRule rule) {
        AncestorChains chains = AncestorChains.of(skeleton, rule);
        int joints = 0;
        int inR = 0;
        int inRCounted = 0;
        int vertices = skeleton.vertexCount();
        int allInR = 0;
        for (int v = 0; v < vertices; v++) {
            int k = 0;
            while (k < 3 && chains.ancestor(v, k + 1) >= 0) {
                k++;
            }
            if (chains.inR(v)) {
                allInR++;
            }
            if (skeleton.isEndSite(v)) {
                continue;
            }
            joints++;
            if (k < 3) {
                inR++;
            }
            if (k + 1 < 3) {
                inRCounted++;
            }
        }
        int vSize = joints + 1;
        return new DegreesOfFreedom(joints, 3 * vSize, 3 * (vSize - 1), inR, count(vSize, inR + 1), inRCounted,
                count(vSize, inRCounted + 1), count(vertices + 1, allInR + 1), rule);
    }

    private static int count(int vSize, int rSize) {
        return 3 * (rSize - 1) + 2 * (vSize - rSize);
    }
}
