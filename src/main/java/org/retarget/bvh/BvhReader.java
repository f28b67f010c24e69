package org.retarget.bvh;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Reads BVH files (Meredith and Maddock 2001) as they occur in the wild: per-joint rotation orders,
 * any channel subset and order, End Sites, names with spaces, {@code :} and {@code .}, CR, LF and
 * CRLF line ends mixed, tabs, scientific notation.
 *
 * <p>Decided outcomes for damaged files (see README, "What bad input gets"):
 * <ul>
 * <li>errors ({@link BvhFormatException}): no HIERARCHY, a second HIERARCHY block, unbalanced braces,
 *     a missing or malformed OFFSET or CHANNELS, an unknown channel name, a row with too few or too
 *     many values, a value that is not a number, no MOTION section;</li>
 * <li>warnings with a repair: {@code Frames:} disagreeing with the rows present (the rows win), a
 *     top-level {@code JOINT} (read as ROOT).</li>
 * </ul>
 * Rotation values become radians.
 */
public final class BvhReader {

    private BvhReader() {
    }

    /** Reads a file; errors name it by its path as given. */
    public static BvhFile read(Path file) {
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
        return parse(file.toString(), bytes);
    }

    /** Parses BVH content; {@code sourceName} is used in messages. */
    public static BvhFile parse(String sourceName, byte[] bytes) {
        return new Parser(sourceName, decode(bytes)).parse();
    }

    /** Parses BVH text; {@code sourceName} is used in messages. */
    public static BvhFile parse(String sourceName, String text) {
        return new Parser(sourceName, text).parse();
    }

    private static String decode(byte[] bytes) {
        int start = bytes.length >= 3 && (bytes[0] & 0xFF) == 0xEF && (bytes[1] & 0xFF) == 0xBB
                && (bytes[2] & 0xFF) == 0xBF ? 3 : 0;
        try {
            return StandardCharsets.UTF_8.newDecoder()
                    .onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(ByteBuffer.wrap(bytes, start, bytes.length - start)).toString();
        } catch (CharacterCodingException e) {
            return new String(bytes, start, bytes.length - start, StandardCharsets.ISO_8859_1);
        }
    }

    /** One pass over the text, line by line; not reusable. */
    private static final class Parser {
        private final String source;
        private final String text;
        private final int length;
        private final List<String> warnings = new ArrayList<>();
        /** Start of the next unread line. */
        private int position;
        /** 1-based number of the line last read. */
        private int lineNumber;
        private int lineStart;
        private int lineEnd;

        Parser(String source, String text) {
            this.source = source;
            this.text = text;
            this.length = text.length();
        }

        private BvhFormatException error(int line, String message) {
            return new BvhFormatException(source, line, message);
        }

        private void warn(int line, String message) {
            warnings.add(source + ":" + line + ": " + message);
        }

        /** Advances to the next line; false at the end of the text. */
        private boolean nextLine() {
            if (position >= length) {
                return false;
            }
            lineStart = position;
            int i = position;
            while (i < length && text.charAt(i) != '\n' && text.charAt(i) != '\r') {
                i++;
            }
            lineEnd = i;
            if (i < length && text.charAt(i) == '\r') {
                i++;
            }
            if (i < length && text.charAt(i) == '\n') {
                i++;
            }
            position = i;
            lineNumber++;
            return true;
        }

        /** Advances to the next line that is not blank and returns its tokens; null at the end. */
        private String[] nextTokens() {
            while (nextLine()) {
                String line = text.substring(lineStart, lineEnd).strip();
                if (!line.isEmpty()) {
                    return tokens(line);
                }
            }
            return null;
        }

        private static String[] tokens(String line) {
            // braces are tokens of their own even when written against a word
            String spaced = line.replace("{", " { ").replace("}", " } ").strip();
            return spaced.split("\\s+");
        }

        private String currentLine() {
            return text.substring(lineStart, lineEnd).strip();
        }

        private static String quote(String s) {
            return "\"" + (s.length() > 40 ? s.substring(0, 40) + "…" : s) + "\"";
        }

        BvhFile parse() {
            String[] t = nextTokens();
            if (t == null) {
                throw error(0, "expected HIERARCHY, found an empty file");
            }
            if (!t[0].equals("HIERARCHY")) {
                throw error(lineNumber, "expected HIERARCHY, found " + quote(currentLine()));
            }
            Skeleton.Builder builder = Skeleton.builder();
            t = nextTokens();
            int roots = 0;
            while (t != null && (t[0].equals("ROOT") || t[0].equals("JOINT"))) {
                if (t[0].equals("JOINT")) {
                    warn(lineNumber, "top-level JOINT read as ROOT");
                }
                readJoint(builder, -1, t);
                roots++;
                t = nextTokens();
            }
            if (roots == 0) {
                throw error(lineNumber, "expected ROOT, found " + (t == null ? "the end of the file" : quote(currentLine())));
            }
            if (t == null) {
                throw error(lineNumber, "expected MOTION after the hierarchy, found the end of the file");
            }
            if (t[0].equals("HIERARCHY")) {
                throw error(lineNumber, "found a second HIERARCHY block; one skeleton per file is supported");
            }
            if (!t[0].equals("MOTION")) {
                throw error(lineNumber, "expected MOTION, found " + quote(currentLine()));
            }
            Skeleton skeleton = builder.build();
            return readMotion(skeleton);
        }

        private void readJoint(Skeleton.Builder builder, int parent, String[] header) {
            int headerLine = lineNumber;
            String name = jointName(header);
            if (name.isEmpty()) {
                throw error(headerLine, "expected a joint name after " + header[0] + ", found nothing");
            }
            String[] t = nextTokens();
            expectOpenBrace(t, header[0] + " " + name);
            double[] offset = readOffset(nextTokens(), name);
            t = nextTokens();
            List<Channel> channels = new ArrayList<>();
            if (t != null && t[0].equals("CHANNELS")) {
                channels = readChannels(t, name);
                t = nextTokens();
            } else {
                throw error(lineNumber, "expected CHANNELS of joint \"" + name + "\", found "
                        + (t == null ? "the end of the file" : quote(currentLine())));
            }
            int self = builder.addJoint(name, parent, offset[0], offset[1], offset[2], channels);
            while (true) {
                if (t == null) {
                    throw error(lineNumber, "expected } closing joint \"" + name + "\" (opened at line "
                            + headerLine + "), found the end of the file");
                }
                if (t[0].equals("}")) {
                    if (t.length > 1) {
                        throw error(lineNumber, "expected a line break after }, found " + quote(currentLine()));
                    }
                    return;
                } else if (t[0].equals("JOINT") || t[0].equals("ROOT")) {
                    readJoint(builder, self, t);
                } else if (t[0].equals("End") && t.length > 1 && t[1].equalsIgnoreCase("Site")) {
                    readEndSite(builder, self, t);
                } else {
                    throw error(lineNumber, "expected JOINT, End Site or } in joint \"" + name + "\", found "
                            + quote(currentLine()));
                }
                t = nextTokens();
            }
        }

        /** The rest of the header line after the keyword, a trailing brace removed. */
        private String jointName(String[] header) {
            String line = currentLine();
            String rest = line.substring(header[0].length()).strip();
            if (rest.endsWith("{")) {
                rest = rest.substring(0, rest.length() - 1).strip();
                position = lineStart + text.substring(lineStart, lineEnd).lastIndexOf('{');
                // re-read the brace as the next line's token
                lineNumber--;
            }
            return rest;
        }

        private void expectOpenBrace(String[] t, String what) {
            if (t == null || !t[0].equals("{")) {
                throw error(lineNumber, "expected { after " + what + ", found "
                        + (t == null ? "the end of the file" : quote(currentLine())));
            }
            if (t.length > 1) {
                // content after the brace on the same line: re-read the line after the brace
                position = lineStart + text.substring(lineStart, lineEnd).indexOf('{') + 1;
                lineNumber--;
            }
        }

        private double[] readOffset(String[] t, String name) {
            if (t == null || !t[0].equals("OFFSET")) {
                throw error(lineNumber, "expected OFFSET of \"" + name + "\", found "
                        + (t == null ? "the end of the file" : quote(currentLine())));
            }
            if (t.length != 4) {
                throw error(lineNumber, "expected OFFSET with 3 numbers for \"" + name + "\", found "
                        + (t.length - 1));
            }
            double[] offset = new double[3];
            for (int a = 0; a < 3; a++) {
                offset[a] = number(t[a + 1], "an OFFSET number");
            }
            return offset;
        }

        private List<Channel> readChannels(String[] t, String name) {
            if (t.length < 2) {
                throw error(lineNumber, "expected a channel count after CHANNELS of \"" + name + "\", found nothing");
            }
            int count;
            try {
                count = Integer.parseInt(t[1]);
            } catch (NumberFormatException e) {
                throw error(lineNumber, "expected a channel count after CHANNELS, found " + quote(t[1]));
            }
            if (count < 0 || count > 6) {
                throw error(lineNumber, "expected 0 to 6 channels for \"" + name + "\", found " + count);
            }
            if (t.length - 2 != count) {
                throw error(lineNumber, "CHANNELS " + count + " of \"" + name + "\" lists " + (t.length - 2)
                        + " channel names");
            }
            List<Channel> channels = new ArrayList<>(count);
            for (int k = 0; k < count; k++) {
                Channel c;
                try {
                    c = Channel.fromBvhName(t[k + 2]);
                } catch (IllegalArgumentException e) {
                    throw error(lineNumber, e.getMessage());
                }
                if (channels.contains(c)) {
                    throw error(lineNumber, "channel " + c.bvhName() + " of \"" + name + "\" is listed twice");
                }
                channels.add(c);
            }
            return channels;
        }

        private void readEndSite(Skeleton.Builder builder, int parent, String[] t) {
            if (t.length < 2 || !t[1].equalsIgnoreCase("Site")) {
                throw error(lineNumber, "expected End Site, found " + quote(currentLine()));
            }
            // "End Site {", and the named "End Site Head_end" of some exporters (the name is dropped)
            if (t[t.length - 1].equals("{")) {
                position = lineStart + text.substring(lineStart, lineEnd).lastIndexOf('{');
                lineNumber--;
            }
            String[] next = nextTokens();
            expectOpenBrace(next, "End Site");
            double[] offset = readOffset(nextTokens(), builder.name(parent) + " End Site");
            next = nextTokens();
            if (next != null && next[0].equals("CHANNELS") && next.length == 2 && next[1].equals("0")) {
                next = nextTokens();
            }
            if (next == null || !next[0].equals("}")) {
                throw error(lineNumber, "expected } closing the End Site of \"" + builder.name(parent) + "\", found "
                        + (next == null ? "the end of the file" : quote(currentLine())));
            }
            builder.addEndSite(parent, offset[0], offset[1], offset[2]);
        }

        private double number(String token, String what) {
            double v = BvhNumbers.parse(token, 0, token.length());
            if (Double.isNaN(v) || Double.isInfinite(v)) {
                throw error(lineNumber, "expected " + what + ", found " + quote(token));
            }
            return v;
        }

        private BvhFile readMotion(Skeleton skeleton) {
            int motionLine = lineNumber;
            String[] t = nextTokens();
            if (t == null || !t[0].startsWith("Frames:")) {
                throw error(t == null ? motionLine : lineNumber, "expected Frames: after MOTION, found "
                        + (t == null ? "the end of the file" : quote(currentLine())));
            }
            String framesText = t[0].length() > "Frames:".length() ? t[0].substring(7) : (t.length > 1 ? t[1] : "");
            int declared;
            try {
                declared = Integer.parseInt(framesText);
            } catch (NumberFormatException e) {
                throw error(lineNumber, "expected a whole number after Frames:, found " + quote(framesText));
            }
            if (declared < 0) {
                throw error(lineNumber, "expected a frame count >= 0 after Frames:, found " + declared);
            }
            int framesLine = lineNumber;
            t = nextTokens();
            String line = t == null ? "" : currentLine();
            if (t == null || !line.startsWith("Frame Time:")) {
                throw error(t == null ? framesLine : lineNumber, "expected Frame Time: after Frames:, found "
                        + (t == null ? "the end of the file" : quote(line)));
            }
            String timeText = line.substring("Frame Time:".length()).strip();
            double frameTime = number(timeText, "a frame time in seconds");
            if (frameTime <= 0) {
                throw error(lineNumber, "expected a frame time > 0 seconds, found " + quote(timeText));
            }
            int columns = skeleton.channelCount();
            double[] values = new double[Math.max(16, Math.min(declared, 1 << 20)) * Math.max(columns, 1)];
            int rows = 0;
            int decimals = 0;
            int firstRowLine = 0;
            while (nextLine()) {
                int i = lineStart;
                int end = lineEnd;
                int count = 0;
                int base = rows * columns;
                if (base + columns > values.length) {
                    values = java.util.Arrays.copyOf(values, Math.max(values.length * 2, base + columns));
                }
                while (true) {
                    while (i < end && (text.charAt(i) == ' ' || text.charAt(i) == '\t')) {
                        i++;
                    }
                    if (i >= end) {
                        break;
                    }
                    int tokenStart = i;
                    while (i < end && text.charAt(i) != ' ' && text.charAt(i) != '\t') {
                        i++;
                    }
                    if (count < columns) {
                        double v = BvhNumbers.parse(text, tokenStart, i);
                        if (Double.isNaN(v) || Double.isInfinite(v)) {
                            throw error(lineNumber, "frame " + (rows + 1) + " value " + (count + 1)
                                    + ": expected a number, found " + quote(text.substring(tokenStart, i)));
                        }
                        values[base + count] = v;
                        if (decimals < BvhWriter.MAX_DECIMALS) {
                            decimals = Math.max(decimals, BvhNumbers.decimals(text, tokenStart, i));
                        }
                    }
                    count++;
                }
                if (count == 0) {
                    continue;
                }
                if (count != columns) {
                    throw error(lineNumber, "frame " + (rows + 1) + " has " + count + " values, expected "
                            + columns + " (sum of CHANNELS)");
                }
                if (rows == 0) {
                    firstRowLine = lineNumber;
                }
                rows++;
            }
            if (rows != declared) {
                warn(rows == 0 ? framesLine : firstRowLine, "Frames: " + declared + " declared but "
                        + rows + " rows found; the " + rows + " rows are used");
            }
            for (int v = 0; v < skeleton.vertexCount(); v++) {
                for (int k = 0; k < skeleton.channelCount(v); k++) {
                    if (skeleton.channel(v, k).isRotation()) {
                        int column = skeleton.channelStart(v) + k;
                        for (int r = 0; r < rows; r++) {
                            values[r * columns + column] = Math.toRadians(values[r * columns + column]);
                        }
                    }
                }
            }
            double[] exact = values.length == rows * columns ? values : java.util.Arrays.copyOf(values, rows * columns);
            Motion motion = Motion.ofOwned(skeleton, frameTime, rows, exact);
            return new BvhFile(motion, Math.min(decimals, BvhWriter.MAX_DECIMALS), warnings);
        }
    }
}
