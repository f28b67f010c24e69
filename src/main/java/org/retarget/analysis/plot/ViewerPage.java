package org.retarget.analysis.plot;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;
import java.util.Locale;
import java.util.Properties;
import org.retarget.analysis.ContactOptions;
import org.retarget.analysis.ContactSpan;
import org.retarget.analysis.Contacts;
import org.retarget.files.AtomicFile;
import org.retarget.files.Json;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The interactive viewer: one self-contained HTML page (three.js and the clips inside, nothing
 * loaded from elsewhere) showing clips side by side or overlaid, with one orbit camera, a floor
 * grid, the first clip's contacts as {@link StickFigureRenderer} draws them (red, solid where the
 * panel keeps the contact, dashed where it is lost) and each clip's planted feet. The page computes
 * joint positions itself, with the project's forward kinematics written again in JavaScript (same
 * conventions, same order of operations), from the clips' channel values packed losslessly by
 * {@link PackedChannels}; docs/viewer.md describes the format and the check mode.
 *
 * <p>Frames: the page's timeline counts the first clip's frames; another clip shows the frame nearest
 * the same time ({@code round(N · dt₀ / dtᵢ)}, its last frame past its end), so clips of the same rate
 * show the same frame number.
 */
public final class ViewerPage {
    private static final String RESOURCES = "/org/retarget/analysis/plot/";
    private static final String WEBJAR = "META-INF/resources/webjars/three.js/";
    /** The most frames sampled to place a clip (its ground and centre). */
    private static final int PLACEMENT_SAMPLES = 4000;

    /**
     * A clip to show.
     *
     * @param file  the file name shown in check mode (the clip's {@code "file"})
     * @param label the panel's label
     * @param feet  its planted feet, {@link Feet#NONE} for none
     */
    public record Clip(String file, String label, Motion motion, Feet feet) {
    }

    /**
     * Planted feet of a clip: the foot vertices and how planted each is per frame, in [0, 1]
     * ({@code weights[t × vertices.length + i]}); the page marks a foot where the weight is ≥ ½.
     */
    public record Feet(int[] vertices, double[] weights) {
        public static final Feet NONE = new Feet(new int[0], new double[0]);

        public Feet {
            vertices = vertices.clone();
            weights = weights.clone();
        }
    }

    /**
     * How the page shows the clips.
     *
     * @param overlay all clips in one panel instead of side by side
     * @param up      the up axis: 1 for y, 2 for z
     */
    public record Options(boolean overlay, int up, ContactOptions contacts) {
        public Options {
            if (up != 1 && up != 2) {
                throw new IllegalArgumentException("up axis must be 1 (y) or 2 (z), was " + up);
            }
        }
    }

    private ViewerPage() {
    }

    /** Writes the page for {@code clips} (at least one, the first's contacts shown) to {@code target}, atomically. */
    public static void write(List<Clip> clips, Options options, Path target) throws IOException {
        AtomicFile.writeBytes(target, out -> write(clips, options, out));
    }

    /** Writes the page for {@code clips} to {@code out}. */
    public static void write(List<Clip> clips, Options options, OutputStream out) throws IOException {
        if (clips.isEmpty()) {
            throw new IllegalArgumentException("nothing to show: no clips");
        }
        String template = resource(RESOURCES + "viewer.html");
        String[] parts = template.split("\\{\\{DATA}}", -1);
        if (parts.length != 2) {
            throw new IllegalStateException("viewer.html must hold {{DATA}} once");
        }
        String title = clips.stream().map(Clip::label).reduce((a, b) -> a + " \u00b7 " + b).orElse("");
        out.write(parts[0].replace("{{TITLE}}", escapeHtml(title)).getBytes(StandardCharsets.UTF_8));
        List<PackedChannels> packed = clips.stream().map(c -> PackedChannels.of(c.motion())).toList();
        ObjectNode json = describe(clips, options, packed);
        write(out, "<script type=\"application/json\" id=\"viewer-data\">" + jsonInScript(json.toString()) + "</script>\n");
        for (int i = 0; i < clips.size(); i++) {
            write(out, "<script type=\"application/octet-stream\" id=\"clip-data-" + i + "\">");
            out.write(Base64.getEncoder().encode(packed.get(i).bytes()));
            write(out, "</script>\n");
        }
        write(out, "<!-- three.js " + threeVersion() + ", " + resource(RESOURCES + "three-LICENSE.txt").strip() + " -->\n");
        write(out, "<script>" + inlineScript("three.min.js", threeJs()) + "</script>\n");
        write(out, "<script>" + inlineScript("viewer.js", resource(RESOURCES + "viewer.js")) + "</script>\n");
        out.write(parts[1].getBytes(StandardCharsets.UTF_8));
    }

    /** The page's data: per clip its skeleton, channels, placement, mapping and feet; the contact segments. */
    static ObjectNode describe(List<Clip> clips, Options options, List<PackedChannels> packed) {
        ObjectMapper mapper = Json.mapper();
        ObjectNode root = mapper.createObjectNode();
        root.put("overlay", options.overlay());
        root.put("up", options.up());
        root.put("contactColour", hex(StickFigureRenderer.contactRgb()));
        Skeleton first = clips.get(0).motion().skeleton();
        ArrayNode array = root.putArray("clips");
        for (int i = 0; i < clips.size(); i++) {
            Clip clip = clips.get(i);
            array.add(describe(mapper, clip, i, options, PanelMapping.of(first, clip.motion().skeleton()),
                    packed.get(i).decimals()));
        }
        ArrayNode segments = root.putArray("contacts");
        for (int[] segment : contactSegments(clips.get(0).motion(), options.contacts())) {
            ArrayNode row = segments.addArray();
            for (int x : segment) {
                row.add(x);
            }
        }
        return root;
    }

    private static ObjectNode describe(ObjectMapper mapper, Clip clip, int index, Options options, PanelMapping mapping,
            int[] channelDecimals) {
        Motion m = clip.motion();
        Skeleton s = m.skeleton();
        ObjectNode node = mapper.createObjectNode();
        node.put("file", clip.file());
        node.put("label", clip.label());
        node.put("colour", hex(StickFigureRenderer.panelRgb(index)));
        node.put("frameTime", m.frameTimeSeconds());
        node.put("frames", m.frameCount());
        node.put("height", s.height());
        node.put("threshold", Contacts.threshold(s, options.contacts()));
        node.put("unit", mapping.unit());
        ArrayNode names = node.putArray("names");
        ArrayNode parents = node.putArray("parents");
        ArrayNode endSites = node.putArray("endSites");
        ArrayNode offsets = node.putArray("offsets");
        ArrayNode starts = node.putArray("channelStarts");
        ArrayNode counts = node.putArray("channelCounts");
        ArrayNode kinds = node.putArray("channelKinds");
        for (int v = 0; v < s.vertexCount(); v++) {
            names.add(s.name(v));
            parents.add(s.parent(v));
            endSites.add(s.isEndSite(v));
            for (int a = 0; a < 3; a++) {
                offsets.add(s.offset(v, a));
            }
            starts.add(s.channelStart(v));
            counts.add(s.channelCount(v));
            for (int k = 0; k < s.channelCount(v); k++) {
                kinds.add(s.channel(v, k).axis() + (s.channel(v, k).isRotation() ? 3 : 0));
            }
        }
        ArrayNode decimals = node.putArray("decimals");
        for (int d : channelDecimals) {
            decimals.add(d);
        }
        ArrayNode standIn = node.putArray("standIn");
        for (int v : mapping.standIn()) {
            standIn.add(v);
        }
        double[] placement = placement(m, options.up());
        ArrayNode centre = node.putArray("centre");
        for (double c : new double[] {placement[0], placement[1], placement[2]}) {
            centre.add(c);
        }
        node.put("extent", placement[3]);
        ArrayNode feet = node.putArray("feet");
        for (int i = 0; i < clip.feet().vertices().length; i++) {
            ObjectNode foot = feet.addObject();
            foot.put("vertex", clip.feet().vertices()[i]);
            ArrayNode runs = foot.putArray("runs");
            for (int[] run : plantedRuns(clip.feet(), i, m.frameCount())) {
                runs.add(run[0]);
                runs.add(run[1]);
            }
        }
        return node;
    }

    /**
     * Where a clip stands: its root's mean position over the frames (sampled) on the two horizontal
     * axes and, on the up axis, the lowest height any vertex reaches (the floor); then the largest
     * horizontal distance of a vertex from that centre. Lengths in the clip's unit.
     */
    static double[] placement(Motion m, int up) {
        Skeleton s = m.skeleton();
        ForwardKinematics fk = new ForwardKinematics(s);
        double[] row = new double[s.channelCount()];
        int every = Math.max(1, m.frameCount() / PLACEMENT_SAMPLES);
        double[] sum = new double[3];
        double lowest = Double.POSITIVE_INFINITY;
        int samples = 0;
        List<double[]> frames = new ArrayList<>();
        for (int t = 0; t < m.frameCount(); t += every) {
            double[] x = fk.compute(m.copyFrame(t, row)).positions().clone();
            frames.add(x);
            for (int a = 0; a < 3; a++) {
                sum[a] += x[a];
            }
            for (int v = 0; v < s.vertexCount(); v++) {
                lowest = Math.min(lowest, x[3 * v + up]);
            }
            samples++;
        }
        double[] centre = {sum[0] / samples, sum[1] / samples, sum[2] / samples};
        centre[up] = lowest;
        double extent = 0;
        for (double[] x : frames) {
            for (int v = 0; v < s.vertexCount(); v++) {
                double d2 = 0;
                for (int a = 0; a < 3; a++) {
                    if (a != up) {
                        d2 += (x[3 * v + a] - centre[a]) * (x[3 * v + a] - centre[a]);
                    }
                }
                extent = Math.max(extent, Math.sqrt(d2));
            }
        }
        return new double[] {centre[0], centre[1], centre[2], extent};
    }

    /**
     * The contact pairs the page draws, as {@code {a, b, first, last}}: vertices a and b of the first
     * clip are the pair shown for their episode from frame {@code first} to {@code last} (the pairs
     * of {@link StickFigureRenderer#activePairs}, frame by frame, joined into runs).
     */
    static List<int[]> contactSegments(Motion first, ContactOptions options) {
        List<ContactSpan> spans = Contacts.detect(first, options);
        int[] instance = Contacts.partInstances(first.skeleton());
        List<int[]> closed = new ArrayList<>();
        List<int[]> open = new ArrayList<>();
        ForwardKinematics fk = new ForwardKinematics(first.skeleton());
        double[] row = new double[first.skeleton().channelCount()];
        int from = spans.stream().mapToInt(ContactSpan::firstFrame).min().orElse(0);
        int to = spans.stream().mapToInt(ContactSpan::lastFrame).max().orElse(-1);
        for (int t = from; t <= to; t++) {
            double[] x = fk.compute(first.copyFrame(t, row)).positions();
            List<int[]> pairs = StickFigureRenderer.activePairs(spans, instance, x, t);
            List<int[]> stillOpen = new ArrayList<>();
            for (int[] pair : pairs) {
                int[] run = null;
                for (int[] o : open) {
                    if (o[0] == pair[0] && o[1] == pair[1] && o[3] == t - 1) {
                        run = o;
                    }
                }
                if (run == null) {
                    run = new int[] {pair[0], pair[1], t, t};
                } else {
                    run[3] = t;
                }
                stillOpen.add(run);
            }
            for (int[] o : open) {
                if (!stillOpen.contains(o)) {
                    closed.add(o);
                }
            }
            open = stillOpen;
        }
        closed.addAll(open);
        closed.sort((p, q) -> p[2] != q[2] ? Integer.compare(p[2], q[2])
                : p[0] != q[0] ? Integer.compare(p[0], q[0]) : Integer.compare(p[1], q[1]));
        return closed;
    }

    /** The runs {@code {first, last}} of frames where foot {@code i} is planted (weight ≥ ½). */
    static List<int[]> plantedRuns(Feet feet, int i, int frames) {
        int k = feet.vertices().length;
        double[] w = feet.weights();
        List<int[]> runs = new ArrayList<>();
        int start = -1;
        for (int t = 0; t <= frames; t++) {
            boolean planted = t < frames && w[t * k + i] >= 0.5;
            if (planted && start < 0) {
                start = t;
            } else if (!planted && start >= 0) {
                runs.add(new int[] {start, t - 1});
                start = -1;
            }
        }
        return runs;
    }

    /** The bundled three.js (the webjar's minified build). */
    static String threeJs() {
        return resource("/" + WEBJAR + threeVersion() + "/three.min.js");
    }

    /** {@code code}, checked to hold nothing that would end its script element early. */
    private static String inlineScript(String name, String code) {
        String lower = code.toLowerCase(Locale.ROOT);
        if (lower.contains("</script") || lower.contains("<!--")) {
            throw new IllegalStateException(name + " holds </script or <!-- and cannot be inlined");
        }
        return code;
    }

    /** The version of the three.js webjar on the class path, e.g. {@code r130}. */
    static String threeVersion() {
        Properties p = new Properties();
        try (InputStream in = ViewerPage.class.getResourceAsStream("/META-INF/maven/org.webjars/three.js/pom.properties")) {
            if (in == null) {
                throw new IllegalStateException("the three.js webjar (org.webjars:three.js) is not on the class path");
            }
            p.load(in);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return p.getProperty("version");
    }

    private static String resource(String name) {
        try (InputStream in = ViewerPage.class.getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalStateException("missing resource " + name);
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** JSON that cannot end the script element it is in: every {@code <} (only ever in strings) as {@code \u003c}. */
    static String jsonInScript(String json) {
        return json.replace("<", "\\u003c");
    }

    static String escapeHtml(String text) {
        return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }

    private static String hex(int rgb) {
        return String.format(Locale.ROOT, "#%06x", rgb);
    }

    private static void write(OutputStream out, String text) throws IOException {
        out.write(text.getBytes(StandardCharsets.UTF_8));
    }
}
