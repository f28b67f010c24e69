package org.retarget.analysis.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Stroke;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.retarget.analysis.ContactOptions;
import org.retarget.analysis.ContactPart;
import org.retarget.analysis.ContactSpan;
import org.retarget.analysis.Contacts;
import org.retarget.files.AtomicFile;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Draws one frame of several motions of the same clip side by side as stick figures (Java2D,
 * antialiased, white background): bones as lines, joints as dots, End Sites as open circles, a
 * circle for the head, one panel per motion with its label, one shared scale and a shared ground
 * line (not in the top view). Contacts are detected in the <em>first</em> motion
 * ({@link Contacts#detect(Motion, ContactOptions)}); while one is active, its closest vertex pair is
 * joined by a red line in every panel — solid where that panel keeps the contact (closer than the
 * threshold), dashed where it does not — and the panel's footer gives the pair's distance there.
 *
 * <p>The scale and each panel's horizontal centre are fixed over a frame range given at
 * construction, so an animation does not zoom or drift. Bones farther from the camera are drawn
 * first and paler. Not thread-safe (holds forward-kinematics buffers).
 */
public final class StickFigureRenderer {
    /** Panel colours in order; red is kept for contacts. */
    private static final Color[] COLOURS = {new Color(0x1f77b4), new Color(0x2ca02c), new Color(0x9467bd),
        new Color(0xff7f0e), new Color(0x8c564b), new Color(0x17becf)};
    private static final Color CONTACT = new Color(0xd62728);
    private static final Color GROUND = new Color(0x9a9a9a);
    private static final Color TEXT = new Color(0x222222);
    private static final Color SUBTLE = new Color(0x777777);
    private static final int TITLE = 34;
    private static final int FOOTER = 46;
    private static final int MARGIN = 18;
    /** The most sampled frames when fixing the scale over a long range. */
    private static final int SCALE_SAMPLES = 4000;

    /** One motion to show and its label. */
    public record Panel(String label, Motion motion) {
    }

    private final List<Panel> panels;
    private final Camera camera;
    private final int panelWidth;
    private final int panelHeight;
    private final List<ContactSpan> contacts;
    private final int[] instance;
    private final double[] thresholds;
    private final ForwardKinematics[] fks;
    private final double[] centreX;
    private final double centreY;
    private final double ground;
    private final double scale;
    private final int[] headEnd;
    /** Per panel: its size relative to the first and its stand-ins for the first's vertices. */
    private final double[] unit;
    private final PanelMapping[] mapping;

    private StickFigureRenderer(List<Panel> panels, Camera camera, int panelWidth, int panelHeight,
            List<ContactSpan> contacts, ContactOptions options, int fromFrame, int toFrame) {
        this.panels = List.copyOf(panels);
        this.camera = camera;
        this.panelWidth = panelWidth;
        this.panelHeight = panelHeight;
        this.contacts = contacts;
        Skeleton first = panels.get(0).motion().skeleton();
        this.instance = Contacts.partInstances(first);
        int n = panels.size();
        this.thresholds = new double[n];
        this.fks = new ForwardKinematics[n];
        this.headEnd = new int[n];
        this.unit = new double[n];
        this.mapping = new PanelMapping[n];
        for (int i = 0; i < n; i++) {
            Skeleton s = panels.get(i).motion().skeleton();
            thresholds[i] = Contacts.threshold(s, options);
            fks[i] = new ForwardKinematics(s);
            headEnd[i] = headEndSite(s);
            mapping[i] = PanelMapping.of(first, s);
            unit[i] = mapping[i].unit();
        }
        // each panel is centred on its root's mean picture-x over the range; the scale is shared
        double[] p = new double[3];
        double minY = Double.POSITIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        int step = Math.max(1, (toFrame - fromFrame + 1) / SCALE_SAMPLES);
        this.centreX = new double[n];
        double halfSpanX = 0;
        for (int i = 0; i < n; i++) {
            Motion m = panels.get(i).motion();
            Skeleton s = m.skeleton();
            double[] row = new double[s.channelCount()];
            int last = Math.min(toFrame, m.frameCount() - 1);
            List<double[]> frames = new ArrayList<>();
            double rootSum = 0;
            for (int t = Math.min(fromFrame, last); t <= last; t += t == last ? 1 : Math.min(step, last - t)) {
                double[] x = fks[i].compute(m.copyFrame(t, row)).positions();
                double[] projected = new double[2 * s.vertexCount()];
                double k = unit[i];
                for (int v = 0; v < s.vertexCount(); v++) {
                    camera.project(k * x[3 * v], k * x[3 * v + 1], k * x[3 * v + 2], p);
                    projected[2 * v] = p[0];
                    projected[2 * v + 1] = p[1];
                    minY = Math.min(minY, p[1]);
                    maxY = Math.max(maxY, p[1]);
                }
                rootSum += projected[0];
                frames.add(projected);
            }
            centreX[i] = rootSum / frames.size();
            for (double[] projected : frames) {
                for (int v = 0; v < s.vertexCount(); v++) {
                    halfSpanX = Math.max(halfSpanX, Math.abs(projected[2 * v] - centreX[i]));
                }
            }
        }
        double spanX = 2 * halfSpanX;
        // the ground: the lowest point of any panel over its whole motion, so it does not move with the range
        double lowest = minY;
        for (int i = 0; i < n && !camera.top(); i++) {
            Motion m = panels.get(i).motion();
            double[] row = new double[m.skeleton().channelCount()];
            int every = Math.max(1, m.frameCount() / SCALE_SAMPLES);
            for (int t = 0; t < m.frameCount(); t += every) {
                double[] x = fks[i].compute(m.copyFrame(t, row)).positions();
                double k = unit[i];
                for (int v = 0; v < m.skeleton().vertexCount(); v++) {
                    camera.project(k * x[3 * v], k * x[3 * v + 1], k * x[3 * v + 2], p);
                    lowest = Math.min(lowest, p[1]);
                }
            }
        }
        minY = lowest;
        double spanY = maxY - minY;
        this.ground = minY;
        this.centreY = (minY + maxY) / 2;
        double areaW = panelWidth - 2.0 * MARGIN;
        double areaH = panelHeight - TITLE - FOOTER - 2.0 * MARGIN;
        double sx = spanX > 0 ? areaW / spanX : Double.POSITIVE_INFINITY;
        double sy = spanY > 0 ? areaH / spanY : Double.POSITIVE_INFINITY;
        double k = Math.min(sx, sy);
        this.scale = Double.isInfinite(k) ? 1 : k;
    }

    /**
     * A renderer of {@code panels} (at least one; the first one's contacts are shown) whose scale is
     * fixed over frames {@code fromFrame..toFrame} (inclusive).
     *
     * @param panelWidth  width of one panel in pixels (the image is {@code panels × panelWidth} wide)
     * @param panelHeight height of the image in pixels
     */
    public static StickFigureRenderer of(List<Panel> panels, Camera camera, int panelWidth, int panelHeight,
            ContactOptions options, int fromFrame, int toFrame) {
        List<ContactSpan> contacts = panels.isEmpty() ? List.of() : Contacts.detect(panels.get(0).motion(), options);
        return of(panels, camera, panelWidth, panelHeight, contacts, options, fromFrame, toFrame);
    }

    /** As {@link #of(List, Camera, int, int, ContactOptions, int, int)} with contacts detected already. */
    public static StickFigureRenderer of(List<Panel> panels, Camera camera, int panelWidth, int panelHeight,
            List<ContactSpan> contacts, ContactOptions options, int fromFrame, int toFrame) {
        if (panels.isEmpty()) {
            throw new IllegalArgumentException("nothing to render: no motions");
        }
        if (panelWidth < 120 || panelHeight < 160) {
            throw new IllegalArgumentException("panels must be at least 120 × 160 pixels, were " + panelWidth + " × "
                    + panelHeight);
        }
        if (fromFrame < 0 || toFrame < fromFrame) {
            throw new IllegalArgumentException("bad frame range " + fromFrame + ".." + toFrame);
        }
        return new StickFigureRenderer(panels, camera, panelWidth, panelHeight, List.copyOf(contacts), options,
                fromFrame, toFrame);
    }

    /** The colour of panel {@code i} (0xRRGGBB), the same in every picture and in the viewer page. */
    public static int panelRgb(int i) {
        return COLOURS[i % COLOURS.length].getRGB() & 0xFFFFFF;
    }

    /** The colour of contact lines (0xRRGGBB). */
    public static int contactRgb() {
        return CONTACT.getRGB() & 0xFFFFFF;
    }

    /** Contact spans detected in the first motion. */
    public List<ContactSpan> contacts() {
        return contacts;
    }

    /** Width of the whole image in pixels. */
    public int width() {
        return panelWidth * panels.size();
    }

    public int height() {
        return panelHeight;
    }

    /** Frame {@code frame} of every panel (clamped to each motion's last frame), side by side. */
    public BufferedImage render(int frame) {
        BufferedImage image = new BufferedImage(width(), panelHeight, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, width(), panelHeight);
            List<int[]> active = activePairs(frame);
            for (int i = 0; i < panels.size(); i++) {
                drawPanel(g, i, frame, active);
            }
        } finally {
            g.dispose();
        }
        return image;
    }

    /** Writes {@link #render(int) frame} as a PNG file, through a temporary file ({@link AtomicFile}). */
    public void writePng(int frame, Path file) throws IOException {
        BufferedImage image = render(frame);
        AtomicFile.writeBytes(file, out -> PngEncoder.write(image, out));
    }

    /**
     * Writes frames {@code from}, {@code from + step}, … up to {@code to} as a GIF that loops forever,
     * {@code delayCentiseconds} per picture, through a temporary file; returns the number of pictures.
     */
    public int writeGif(Path file, int from, int to, int step, int delayCentiseconds) throws IOException {
        if (step < 1) {
            throw new IllegalArgumentException("step must be >= 1, was " + step);
        }
        int[] count = {0};
        AtomicFile.writeBytes(file, out -> {
            try (AnimatedGif animation = AnimatedGif.start(out, delayCentiseconds)) {
                for (int t = from; t <= to; t += step) {
                    animation.add(render(t));
                    count[0]++;
                }
            }
        });
        return count[0];
    }

    /**
     * Where vertex {@code v} of panel {@code panel} is drawn at {@code frame}: picture x and y in
     * pixels of the whole image.
     */
    public double[] pixel(int panel, int frame, int v) {
        Motion m = panels.get(panel).motion();
        double[] x = fks[panel].compute(m.frame(Math.min(frame, m.frameCount() - 1))).positions();
        double[] p = new double[3];
        camera.project(x[3 * v], x[3 * v + 1], x[3 * v + 2], p);
        return new double[] {panelMidX(panel) + (p[0] - centreX[panel]) * scale, panelMidY() - (p[1] - centreY) * scale};
    }

    /** The picture row of the ground line. */
    public double groundRow() {
        return panelMidY() - (ground - centreY) * scale;
    }

    private double panelMidX(int panel) {
        return panel * panelWidth + panelWidth / 2.0;
    }

    private double panelMidY() {
        return TITLE + MARGIN + (panelHeight - TITLE - FOOTER - 2.0 * MARGIN) / 2;
    }

    /** One pair per contact episode active at {@code frame}: the closest in the first motion there. */
    private List<int[]> activePairs(int frame) {
        Motion first = panels.get(0).motion();
        if (frame >= first.frameCount()) {
            return List.of();
        }
        double[] x = new ForwardKinematics(first.skeleton()).compute(first.frame(frame)).positions();
        return activePairs(contacts, instance, x, frame);
    }

    /**
     * The contact pairs drawn at {@code frame}: of the spans active there, one pair per pair of part
     * instances (one contact episode, {@link Contacts#partInstances}), the closest in {@code x}, the
     * first motion's positions at that frame; in the order the episodes first appear in {@code contacts}.
     */
    static List<int[]> activePairs(List<ContactSpan> contacts, int[] instance, double[] x, int frame) {
        List<int[]> best = new ArrayList<>();
        List<Double> bestDistance = new ArrayList<>();
        for (ContactSpan c : contacts) {
            if (frame < c.firstFrame() || frame > c.lastFrame()) {
                continue;
            }
            double d = distance(x, c.vertexA(), c.vertexB());
            int ia = instance[c.vertexA()];
            int ib = instance[c.vertexB()];
            int found = -1;
            for (int k = 0; k < best.size(); k++) {
                if (instance[best.get(k)[0]] == ia && instance[best.get(k)[1]] == ib) {
                    found = k;
                }
            }
            if (found < 0) {
                best.add(new int[] {c.vertexA(), c.vertexB()});
                bestDistance.add(d);
            } else if (d < bestDistance.get(found)) {
                best.set(found, new int[] {c.vertexA(), c.vertexB()});
                bestDistance.set(found, d);
            }
        }
        return best;
    }

    private void drawPanel(Graphics2D g, int i, int frame, List<int[]> active) {
        Panel panel = panels.get(i);
        Motion m = panel.motion();
        Skeleton s = m.skeleton();
        int t = Math.min(frame, m.frameCount() - 1);
        double[] x = fks[i].compute(m.frame(t)).positions();
        int n = s.vertexCount();
        double[] sx = new double[n];
        double[] sy = new double[n];
        double[] depth = new double[n];
        double[] p = new double[3];
        double nearest = Double.NEGATIVE_INFINITY;
        double farthest = Double.POSITIVE_INFINITY;
        int left = i * panelWidth;
        double midX = panelMidX(i);
        double midY = panelMidY();
        double k = unit[i];
        for (int v = 0; v < n; v++) {
            camera.project(k * x[3 * v], k * x[3 * v + 1], k * x[3 * v + 2], p);
            sx[v] = midX + (p[0] - centreX[i]) * scale;
            sy[v] = midY - (p[1] - centreY) * scale;
            depth[v] = p[2];
            nearest = Math.max(nearest, p[2]);
            farthest = Math.min(farthest, p[2]);
        }
        double depthRange = nearest - farthest;
        Color colour = COLOURS[i % COLOURS.length];

        if (i > 0) {
            g.setColor(new Color(0xe4e4e4));
            g.setStroke(new BasicStroke(1f));
            g.drawLine(left, 8, left, panelHeight - 8);
        }
        if (!camera.top()) {
            double gy = midY - (ground - centreY) * scale;
            g.setColor(GROUND);
            g.setStroke(new BasicStroke(1.5f));
            g.draw(new Line2D.Double(left + 10, gy, left + panelWidth - 10, gy));
        }

        float width = (float) Math.max(2.0, Math.min(4.0, panelWidth / 110.0));
        Stroke bone = new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND);
        Integer[] order = new Integer[n];
        for (int v = 0; v < n; v++) {
            order[v] = v;
        }
        Arrays.sort(order, (a, b) -> Double.compare(boneDepth(s, depth, a), boneDepth(s, depth, b)));
        g.setStroke(bone);
        for (int v : order) {
            int parent = s.parent(v);
            if (parent < 0) {
                continue;
            }
            g.setColor(shade(colour, depthRange > 0 ? (boneDepth(s, depth, v) - farthest) / depthRange : 1));
            g.draw(new Line2D.Double(sx[parent], sy[parent], sx[v], sy[v]));
        }
        if (headEnd[i] >= 0) {
            int e = headEnd[i];
            int h = s.parent(e);
            double cx = (sx[e] + sx[h]) / 2;
            double cy = (sy[e] + sy[h]) / 2;
            double r = 0.5 * Math.hypot(sx[e] - sx[h], sy[e] - sy[h]);
            double worldR = 0.5 * s.boneLength(e) * scale * unit[i];
            double radius = Math.max(r, 0.8 * worldR);
            g.setColor(shade(colour, depthRange > 0 ? (depth[e] - farthest) / depthRange : 1));
            g.setStroke(new BasicStroke(width * 0.8f));
            g.draw(new Ellipse2D.Double(cx - radius, cy - radius, 2 * radius, 2 * radius));
        }
        double dot = width * 1.15;
        for (int v : order) {
            Color c = shade(colour, depthRange > 0 ? (depth[v] - farthest) / depthRange : 1);
            if (s.isEndSite(v)) {
                g.setColor(Color.WHITE);
                g.fill(new Ellipse2D.Double(sx[v] - dot, sy[v] - dot, 2 * dot, 2 * dot));
                g.setColor(c);
                g.setStroke(new BasicStroke(1.4f));
                g.draw(new Ellipse2D.Double(sx[v] - dot, sy[v] - dot, 2 * dot, 2 * dot));
            } else {
                double r = s.parent(v) < 0 ? dot * 1.5 : dot;
                g.setColor(c.darker());
                g.fill(new Ellipse2D.Double(sx[v] - r, sy[v] - r, 2 * r, 2 * r));
            }
        }

        List<String> notes = new ArrayList<>();
        for (int[] firstPair : active) {
            int[] pair = {mapping[i].standIn(firstPair[0]), mapping[i].standIn(firstPair[1])};
            int a = pair[0];
            int b = pair[1];
            if (a >= n || b >= n || a == b) {
                continue;
            }
            double d = distance(x, a, b);
            boolean kept = d < thresholds[i];
            g.setColor(CONTACT);
            g.setStroke(kept ? new BasicStroke(2.2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND)
                    : new BasicStroke(2.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND, 1f, new float[] {5f, 4f}, 0f));
            g.draw(new Line2D.Double(sx[a], sy[a], sx[b], sy[b]));
            double ring = dot * 2.4;
            g.setStroke(new BasicStroke(1.8f));
            for (int v : pair) {
                g.draw(new Ellipse2D.Double(sx[v] - ring, sy[v] - ring, 2 * ring, 2 * ring));
            }
            notes.add(String.format(Locale.ROOT, "%s\u2013%s %.2f (%.1f%%)", shortName(s.name(a)),
                    shortName(s.name(b)), d, 100 * d / s.height()));
        }

        g.setColor(TEXT);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 15));
        FontMetrics fm = g.getFontMetrics();
        String title = fit(panel.label(), fm, panelWidth - 16);
        g.drawString(title, (float) (midX - fm.stringWidth(title) / 2.0), 22f);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
        fm = g.getFontMetrics();
        g.setColor(SUBTLE);
        String info = String.format(Locale.ROOT, "frame %d \u00b7 %.3f s \u00b7 %s", t, t * m.frameTimeSeconds(),
                camera.describe());
        g.drawString(fit(info, fm, panelWidth - 12), left + 8f, panelHeight - FOOTER + 16f);
        if (!notes.isEmpty()) {
            g.setColor(CONTACT);
            String line = String.join(" \u00b7 ", notes.subList(0, Math.min(2, notes.size())))
                    + (notes.size() > 2 ? " +" + (notes.size() - 2) : "");
            g.drawString(fit(line, fm, panelWidth - 12), left + 8f, panelHeight - FOOTER + 33f);
        }
    }

    /** Mixes {@code c} toward white: nearest ({@code nearness} 1) full colour, farthest 45 % paler. */
    private static Color shade(Color c, double nearness) {
        double w = 0.45 * (1 - Math.max(0, Math.min(1, nearness)));
        return new Color((int) Math.round(c.getRed() + (255 - c.getRed()) * w),
                (int) Math.round(c.getGreen() + (255 - c.getGreen()) * w),
                (int) Math.round(c.getBlue() + (255 - c.getBlue()) * w));
    }

    private static double boneDepth(Skeleton s, double[] depth, int v) {
        int p = s.parent(v);
        return p < 0 ? depth[v] : (depth[v] + depth[p]) / 2;
    }

    private static double distance(double[] x, int a, int b) {
        double dx = x[3 * a] - x[3 * b];
        double dy = x[3 * a + 1] - x[3 * b + 1];
        double dz = x[3 * a + 2] - x[3 * b + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /** An End Site of the head whose parent is of the head too, or −1. */
    private static int headEndSite(Skeleton s) {
        ContactPart[] parts = Contacts.parts(s);
        for (int v = 0; v < s.vertexCount(); v++) {
            int p = s.parent(v);
            if (s.isEndSite(v) && p >= 0 && parts[v] == ContactPart.HEAD && parts[p] == ContactPart.HEAD) {
                return v;
            }
        }
        return -1;
    }

    private static String shortName(String name) {
        return name.endsWith("_End") ? name.substring(0, name.length() - 4) + "\u2032" : name;
    }

    private static String fit(String text, FontMetrics fm, int width) {
        if (fm.stringWidth(text) <= width) {
            return text;
        }
        String t = text;
        while (t.length() > 1 && fm.stringWidth(t + "\u2026") > width) {
            t = t.substring(0, t.length() - 1);
        }
        return t + "\u2026";
    }
}
