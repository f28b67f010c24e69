package org.retarget.analysis.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.text.DecimalFormat;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTickUnit;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYBlockRenderer;
import org.jfree.chart.title.PaintScaleLegend;
import org.jfree.chart.title.TextTitle;
import org.jfree.chart.ui.RectangleAnchor;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.chart.ui.RectangleInsets;
import org.jfree.data.xy.DefaultXYZDataset;
import org.retarget.analysis.AngleHistogram;
import org.retarget.analysis.JointStatistics;
import org.retarget.files.AtomicFile;

/**
 * Draws (ζ, ω) histograms as heat maps in the manner of the paper's Figs. 6–7 (and of
 * Ramachandran plots) with JFreeChart: ω (torsion) on the horizontal axis, 0–360°, ζ (vector
 * angle) on the vertical axis, 0–180°, one block per non-empty bin coloured on a log scale from
 * cool (rare) to warm (frequent); never-visited bins stay white. The title names the joint and the
 * sample size. Needs no display ({@code java.awt.headless=true}).
 */
public final class HeatMapPlotter {
    /** Width and height of a single joint's picture, pixels. */
    public static final int WIDTH = 760;
    public static final int HEIGHT = 480;

    private final String sampleNote;

    private HeatMapPlotter(String sampleNote) {
        this.sampleNote = sampleNote;
    }

    /** A plotter whose subtitles end with {@code sampleNote}, e.g. "1% of 812,430 frames". */
    public static HeatMapPlotter withNote(String sampleNote) {
        return new HeatMapPlotter(sampleNote);
    }

    /** The chart of one joint, titled {@code title} (the joint name if empty). */
    public JFreeChart chart(JointStatistics joint, String title) {
        AngleHistogram h = joint.histogram();
        int n = h.nonEmpty();
        double[] xs = new double[n];
        double[] ys = new double[n];
        double[] zs = new double[n];
        for (int k = 0; k < n; k++) {
            xs[k] = h.omegaFrom(h.bin(k));
            ys[k] = h.zetaFrom(h.bin(k));
            zs[k] = h.countAt(k);
        }
        DefaultXYZDataset data = new DefaultXYZDataset();
        data.addSeries("samples", new double[][] {xs, ys, zs});
        LogPaintScale scale = new LogPaintScale(h.maxCount());
        XYBlockRenderer renderer = new XYBlockRenderer();
        renderer.setBlockWidth(h.binDegrees());
        renderer.setBlockHeight(h.binDegrees());
        renderer.setBlockAnchor(RectangleAnchor.BOTTOM_LEFT);
        renderer.setPaintScale(scale);
        NumberAxis omega = new NumberAxis("ω, torsion (degrees)");
        omega.setRange(0, 360);
        omega.setTickUnit(new NumberTickUnit(60, new DecimalFormat("0")));
        NumberAxis zeta = new NumberAxis("ζ, vector angle (degrees)");
        zeta.setRange(0, 180);
        zeta.setTickUnit(new NumberTickUnit(30, new DecimalFormat("0")));
        XYPlot plot = new XYPlot(data, omega, zeta, renderer);
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(new Color(0, 0, 0, 40));
        plot.setRangeGridlinePaint(new Color(0, 0, 0, 40));
        plot.setDomainGridlineStroke(new BasicStroke(0.5f));
        plot.setRangeGridlineStroke(new BasicStroke(0.5f));
        plot.setOutlinePaint(Color.GRAY);
        plot.setAxisOffset(RectangleInsets.ZERO_INSETS);
        String heading = title.isEmpty() ? joint.name() : title;
        JFreeChart chart = new JFreeChart(String.format(Locale.ROOT, "%s  (n = %,d)", heading, joint.samples()),
                new Font(Font.SANS_SERIF, Font.BOLD, 16), plot, false);
        chart.setBackgroundPaint(Color.WHITE);
        chart.addSubtitle(new TextTitle(String.format(Locale.ROOT, "ζ at %s; %.1f%% of the %s° bins visited; %s",
                joint.angleVertex().isEmpty() ? "its parent" : joint.angleVertex(), 100 * h.coverage(),
                number(h.binDegrees()), sampleNote), new Font(Font.SANS_SERIF, Font.PLAIN, 12)));
        LogAxis countAxis = new LogAxis("samples per bin");
        countAxis.setBase(2);
        countAxis.setRange(1, scale.getUpperBound());
        int step = (int) Math.max(1, Math.ceil(Math.log(scale.getUpperBound()) / Math.log(2) / 8));
        countAxis.setTickUnit(new NumberTickUnit(step, new DecimalFormat("#,##0")));
        countAxis.setMinorTickCount(0);
        countAxis.setNumberFormatOverride(new DecimalFormat("#,##0"));
        countAxis.setTickLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10));
        countAxis.setLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
        PaintScaleLegend legend = new PaintScaleLegend(scale, countAxis);
        legend.setPosition(RectangleEdge.RIGHT);
        legend.setStripWidth(14);
        legend.setSubdivisionCount(1024);
        legend.setAxisOffset(4);
        legend.setMargin(new RectangleInsets(30, 8, 30, 8));
        legend.setBackgroundPaint(Color.WHITE);
        chart.addSubtitle(legend);
        return chart;
    }

    /** Writes one joint's heat map as a {@link #WIDTH} × {@link #HEIGHT} PNG. */
    public void writePng(JointStatistics joint, Path file) throws IOException {
        BufferedImage image = chart(joint, "").createBufferedImage(WIDTH, HEIGHT);
        AtomicFile.writeBytes(file, out -> PngEncoder.write(image, out));
    }

    /** A labelled panel of a figure: a joint, or nothing found for the label. */
    public record Panel(String label, Optional<JointStatistics> joint) {
    }

    /**
     * Writes several panels into one PNG, {@code columns} per row, each {@link #WIDTH} ×
     * {@link #HEIGHT}; a panel without a joint says so.
     */
    public void writeFigure(List<Panel> panels, int columns, Path file) throws IOException {
        int rows = (panels.size() + columns - 1) / columns;
        BufferedImage image = new BufferedImage(columns * WIDTH, rows * HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, image.getWidth(), image.getHeight());
            for (int i = 0; i < panels.size(); i++) {
                Panel p = panels.get(i);
                Rectangle2D area = new Rectangle2D.Double((i % columns) * WIDTH, (i / columns) * HEIGHT, WIDTH, HEIGHT);
                if (p.joint().isPresent()) {
                    JointStatistics j = p.joint().get();
                    chart(j, p.label() + ": " + j.name()).draw(g, area);
                } else {
                    g.setColor(Color.DARK_GRAY);
                    g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 16));
                    g.drawString(p.label() + ": no joint with vector–torsion samples", (int) area.getX() + 40,
                            (int) area.getCenterY());
                }
            }
        } finally {
            g.dispose();
        }
        AtomicFile.writeBytes(file, out -> PngEncoder.write(image, out));
    }

    private static String number(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }
}
