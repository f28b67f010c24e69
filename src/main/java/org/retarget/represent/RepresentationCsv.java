package org.retarget.represent;

import java.io.IOException;
import java.io.Writer;
import java.math.BigDecimal;
import java.math.RoundingMode;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Skeleton;

/**
 * Writes ρ′ as CSV: header {@code frame,joint,representation,v1,v2,v3}, frames numbered from 0,
 * then vertices in file order (joints and End Sites), one row each:
 * <ul>
 * <li>{@code euler} for a vertex in R: v1..v3 its rotation channels in its own channel order, in
 * degrees; a joint with fewer than three rotation channels leaves the remaining cells empty (an
 * End Site in R, having none, leaves all three empty);</li>
 * <li>{@code position}, just before the {@code euler} row, for a vertex in R with position channels
 * (the ROOT: the global placement the paper gives to v0): v1..v3 its position channels in channel
 * order, in file units, empty where it has fewer;</li>
 * <li>{@code vector-torsion} for every other vertex: v1 = ζ in [0, 180], v2 = ω in [0, 360), in
 * degrees, v3 empty.</li>
 * </ul>
 * Numbers are written with {@code Locale.ROOT} conventions (a dot, no grouping), rounded half-even
 * to a fixed number of decimals; an ω that rounds to 360 is written as 0.
 */
public final class RepresentationCsv {
    /** The header line. */
    public static final String HEADER = "frame,joint,representation,v1,v2,v3";

    private final int decimals;

    private RepresentationCsv(int decimals) {
        if (decimals < 0 || decimals > 17) {
            throw new IllegalArgumentException("--decimals must be in 0..17, was " + decimals);
        }
        this.decimals = decimals;
    }

    /** A writer rounding to {@code decimals} places. */
    public static RepresentationCsv withDecimals(int decimals) {
        return new RepresentationCsv(decimals);
    }

    /**
     * Writes {@code rep}; {@code endSites} false leaves End Site rows out.
     *
     * @return the number of data rows written
     */
    public long write(MixedRepresentation rep, boolean endSites, Writer out) throws IOException {
        Skeleton s = rep.skeleton();
        AncestorChains chains = rep.chains();
        StringBuilder line = new StringBuilder(128);
        out.write(HEADER);
        out.write('\n');
        long rows = 0;
        for (int t = 0; t < rep.frameCount(); t++) {
            for (int v = 0; v < s.vertexCount(); v++) {
                if (!endSites && s.isEndSite(v)) {
                    continue;
                }
                if (chains.inR(v)) {
                    if (hasPosition(s, v)) {
                        start(line, t, s.name(v), "position");
                        int written = 0;
                        for (int k = 0; k < s.channelCount(v); k++) {
                            if (!s.channel(v, k).isRotation()) {
                                line.append(',').append(number(rep.channel(t, v, k)));
                                written++;
                            }
                        }
                        finish(line, written, out);
                        rows++;
                    }
                    start(line, t, s.name(v), "euler");
                    int written = 0;
                    for (int k = 0; k < s.channelCount(v); k++) {
                        Channel c = s.channel(v, k);
                        if (c.isRotation() && written < 3) {
                            line.append(',').append(number(Math.toDegrees(rep.channel(t, v, k))));
                            written++;
                        }
                    }
                    finish(line, written, out);
                } else {
                    start(line, t, s.name(v), "vector-torsion");
                    line.append(',').append(number(Math.toDegrees(rep.zeta(t, v))));
                    String omega = number(Math.toDegrees(rep.omega(t, v)));
                    if (new BigDecimal(omega).compareTo(BigDecimal.valueOf(360)) >= 0) {
                        omega = number(0.0);
                    }
                    line.append(',').append(omega);
                    finish(line, 2, out);
                }
                rows++;
            }
        }
        out.flush();
        return rows;
    }

    private static boolean hasPosition(Skeleton s, int v) {
        for (int k = 0; k < s.channelCount(v); k++) {
            if (!s.channel(v, k).isRotation()) {
                return true;
            }
        }
        return false;
    }

    private static void start(StringBuilder line, int frame, String name, String kind) {
        line.setLength(0);
        line.append(frame).append(',').append(quote(name)).append(',').append(kind);
    }

    private static void finish(StringBuilder line, int written, Writer out) throws IOException {
        for (int k = written; k < 3; k++) {
            line.append(',');
        }
        line.append('\n');
        out.append(line);
    }

    /** A CSV field: quoted when it holds a comma, quote or line break (RFC 4180). */
    static String quote(String field) {
        if (field.indexOf(',') < 0 && field.indexOf('"') < 0 && field.indexOf('\n') < 0 && field.indexOf('\r') < 0) {
            return field;
        }
        return '"' + field.replace("\"", "\"\"") + '"';
    }

    private String number(double value) {
        BigDecimal d = new BigDecimal(value).setScale(decimals, RoundingMode.HALF_EVEN);
        if (d.signum() == 0) {
            d = d.abs();
        }
        return d.toPlainString();
    }
}
