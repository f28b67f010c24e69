package org.retarget.represent;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.math.BigDecimal;
import java.math.RoundingMode;
import org.retarget.files.CsvFields;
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
            throw new IllegalArgumentException("decimals must be in 0..17, was " + decimals);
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

    /**
     * Reads ρ′ written by {@link #write} (End Sites included) back, for {@code skeleton} and the
     * ancestor rule it was written with; {@link MixedRepresentation#positions} then rebuilds the
     * motion's positions (to the written precision).
     *
     * @throws IOException with {@code name:line: ...} when a row is malformed, names an unknown
     *                     vertex, has the wrong kind for the rule, or a (frame, vertex) is missing
     */
    public static MixedRepresentation read(Skeleton skeleton, AncestorRule rule, Reader in, String name)
            throws IOException {
        AncestorChains chains = AncestorChains.of(skeleton, rule);
        int n = skeleton.vertexCount();
        int c = skeleton.channelCount();
        Map<String, Integer> index = new HashMap<>();
        for (int v = 0; v < n; v++) {
            index.putIfAbsent(skeleton.name(v), v);
        }
        List<double[]> rowList = new ArrayList<>();
        List<double[]> zetaList = new ArrayList<>();
        List<double[]> omegaList = new ArrayList<>();
        List<boolean[]> seen = new ArrayList<>();
        BufferedReader r = new BufferedReader(in);
        String line = r.readLine();
        if (line == null || !line.strip().equals(HEADER)) {
            throw new IOException(name + ":1: expected the header " + HEADER + ", found "
                    + (line == null ? "an empty file" : "\"" + line + "\""));
        }
        int lineNumber = 1;
        while ((line = r.readLine()) != null) {
            lineNumber++;
            if (line.isBlank()) {
                continue;
            }
            String where = name + ":" + lineNumber + ": ";
            List<String> f = fields(line);
            if (f.size() != 6) {
                throw new IOException(where + "expected 6 fields, found " + f.size());
            }
            int t;
            try {
                t = Integer.parseInt(f.get(0));
            } catch (NumberFormatException e) {
                throw new IOException(where + "expected a frame number, found \"" + f.get(0) + "\"", e);
            }
            Integer vertex = index.get(f.get(1));
            if (vertex == null || t < 0) {
                throw new IOException(where + (t < 0 ? "negative frame " + t : "no vertex named \"" + f.get(1) + "\""));
            }
            int v = vertex;
            while (rowList.size() <= t) {
                rowList.add(new double[c]);
                zetaList.add(new double[n]);
                omegaList.add(new double[n]);
                seen.add(new boolean[n]);
            }
            String kind = f.get(2);
            boolean expectEuler = chains.inR(v);
            try {
                if (kind.equals("vector-torsion") && !expectEuler) {
                    zetaList.get(t)[v] = Math.toRadians(Double.parseDouble(f.get(3)));
                    omegaList.get(t)[v] = Math.toRadians(Double.parseDouble(f.get(4)));
                    seen.get(t)[v] = true;
                } else if ((kind.equals("euler") || kind.equals("position")) && expectEuler) {
                    boolean rotation = kind.equals("euler");
                    int k = 0;
                    int start = skeleton.channelStart(v);
                    for (int ch = 0; ch < skeleton.channelCount(v); ch++) {
                        if (skeleton.channel(v, ch).isRotation() == rotation && k < 3) {
                            double value = Double.parseDouble(f.get(3 + k++));
                            rowList.get(t)[start + ch] = rotation ? Math.toRadians(value) : value;
                        }
                    }
                    if (rotation) {
                        seen.get(t)[v] = true;
                    }
                } else {
                    throw new IOException(where + skeleton.name(v) + " is " + (expectEuler ? "in R" : "not in R")
                            + " under the ancestor rule " + rule + ", so its rows are "
                            + (expectEuler ? "euler" : "vector-torsion") + ", found " + kind);
                }
            } catch (NumberFormatException e) {
                throw new IOException(where + "expected numbers in v1..v3, found " + line, e);
            }
        }
        int frames = rowList.size();
        double[] rows = new double[frames * c];
        double[] zeta = new double[frames * n];
        double[] omega = new double[frames * n];
        for (int t = 0; t < frames; t++) {
            for (int v = 0; v < n; v++) {
                if (!seen.get(t)[v]) {
                    throw new IOException(name + ": frame " + t + " has no row for " + skeleton.name(v));
                }
            }
            System.arraycopy(rowList.get(t), 0, rows, t * c, c);
            System.arraycopy(zetaList.get(t), 0, zeta, t * n, n);
            System.arraycopy(omegaList.get(t), 0, omega, t * n, n);
        }
        return MixedRepresentation.ofParts(chains, frames, rows, zeta, omega);
    }

    /** The fields of one CSV line (RFC 4180 quotes). */
    static List<String> fields(String line) {
        List<String> out = new ArrayList<>();
        StringBuilder cur = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < line.length(); i++) {
            char ch = line.charAt(i);
            if (quoted) {
                if (ch == '"' && i + 1 < line.length() && line.charAt(i + 1) == '"') {
                    cur.append('"');
                    i++;
                } else if (ch == '"') {
                    quoted = false;
                } else {
                    cur.append(ch);
                }
            } else if (ch == '"') {
                quoted = true;
            } else if (ch == ',') {
                out.add(cur.toString());
                cur.setLength(0);
            } else {
                cur.append(ch);
            }
        }
        out.add(cur.toString());
        return out;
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
        line.append(frame).append(',').append(CsvFields.quote(name)).append(',').append(kind);
    }

    private static void finish(StringBuilder line, int written, Writer out) throws IOException {
        for (int k = written; k < 3; k++) {
            line.append(',');
        }
        line.append('\n');
        out.append(line);
    }

    private String number(double value) {
        BigDecimal d = new BigDecimal(value).setScale(decimals, RoundingMode.HALF_EVEN);
        if (d.signum() == 0) {
            d = d.abs();
        }
        return d.toPlainString();
    }
}
