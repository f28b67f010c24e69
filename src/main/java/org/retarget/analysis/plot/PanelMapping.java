package org.retarget.analysis.plot;

import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.Skeleton;

/**
 * How a panel's motion is drawn beside the first panel's: its size relative to the first (1 on
 * the first motion's tree; another rig is drawn at the first's size, whatever its units), and which
 * of its vertices stands for each vertex of the first motion (for the contact lines: the identity on
 * the same tree, else the vertex the automatic {@link Correspondence} maps the nearest mapped
 * ancestor to, 0 where none is).
 *
 * @param unit    the factor that brings the panel's lengths to the first motion's
 * @param standIn for each vertex of the first motion, the panel's vertex drawn in its place
 */
public record PanelMapping(double unit, int[] standIn) {

    public PanelMapping {
        standIn = standIn.clone();
    }

    /** The mapping of a panel on skeleton {@code s} next to the first panel on {@code first}. */
    public static PanelMapping of(Skeleton first, Skeleton s) {
        int[] standIn = new int[first.vertexCount()];
        if (Correspondence.sameTree(first, s)) {
            for (int v = 0; v < standIn.length; v++) {
                standIn[v] = v;
            }
            return new PanelMapping(1, standIn);
        }
        Correspondence map = Correspondence.automatic(first, s);
        for (int v = 0; v < standIn.length; v++) {
            int w = -1;
            for (int u = v; u >= 0 && w < 0; u = first.parent(u)) {
                w = map.targetOf(u);
            }
            standIn[v] = Math.max(w, 0);
        }
        return new PanelMapping(1 / map.sizeRatio(), standIn);
    }

    /** The panel's vertex drawn for vertex {@code v} of the first motion. */
    public int standIn(int v) {
        return standIn[v];
    }

    @Override
    public int[] standIn() {
        return standIn.clone();
    }
}
