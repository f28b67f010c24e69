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
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Reads BVH files (Meredith and Maddock 2001) as they occur in the wild: per-joint rotation orders,
 * any channel subset and order, End Sites, names with spaces, {@code :} and {@code .}, a joint
 * named {@code End}, CR, LF and CRLF line ends mixed, tabs, blank lines, scientific notation.
 *
 * <p>The hierarchy is read as a stream of tokens (braces are tokens even when written against a
 * word), except that a joint's name is the rest of its line up to a brace, so that names may hold
 * spaces, and that the channel names of a {@code CHANNELS} line must be on that line. The motion
 * is read line by line: one frame per non-blank line. Keywords are matched ignoring ASCII case.
 *
 * <p>Every decided outcome for damaged input is listed in {@code docs/bad-input.md}. In short:
 * <ul>
 * <li>errors ({@link BvhFormatException}, one line {@code FILE:LINE: expected ..., found ...}): no
 *     HIERARCHY, a second HIERARCHY block, unbalanced braces, a missing or malformed OFFSET or
 *     CHANNELS, an unknown or repeated channel name, a row with too few or too many values, a value
 *     that is not a finite decimal number, no MOTION section, no {@code Frames:} or
 *     {@code Frame Time:} line, a frame time that is not positive;</li>
 * <li>warnings with a repair (in {@link BvhFile#warnings()}): {@code Frames:} disagreeing with the
 *     rows present (the rows win), a top-level {@code JOINT} (read as ROOT), a named
 *     {@code End Site NAME} (the name is dropped), joint names used more than once (kept), position
 *     channels below the root near 0 in every frame under {@link PositionReading#AUTO} (read as added
 *     to the OFFSET).</li>
 * </ul>
 * Rotation values become radians ({@link Math#toRadians}); nothing else is converted.
 */
public final class BvhReader {

    private BvhReader() {
    }

    /** Reads a file; errors name it by its path as given. Position channels: {@link PositionReading#AUTO}. */
    public static BvhFile read(Path file) {
        return read(file, PositionReading.AUTO);
    }

    /** Reads a file, its position channels below the roots by {@code reading}. */
    public static BvhFile read(Path file, PositionReading reading) {
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
        return parse(file.toString(), bytes, reading);
    }

    /**
     * Reads only the skeleton of a file: the MOTION section is not read and may be absent (a
     * hierarchy-only file, as character rigs are often shipped). Errors in the hierarchy are
     * reported as by {@link #read}.
     */
    public static Skeleton readSkeleton(Path file) {
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
        return parseSkeleton(file.toString(), bytes);
    }

    /** The skeleton of BVH content, as {@link #readSkeleton(Path)}. */
    public static Skeleton parseSkeleton(String sourceName, byte[] bytes) {
        Parser parser = new Parser(sourceName, bytes, byteOrderMarkLength(bytes));
        parser.skeletonOnly = true;
        return parser.parse().motion().skeleton();
    }

    private static int byteOrderMarkLength(byte[] bytes) {
        return bytes.length >= 3 && (bytes[0] & 0xFF) == 0xEF && (bytes[1] & 0xFF) == 0xBB
                && (bytes[2] & 0xFF) == 0xBF ? 3 : 0;
    }

    /**
     * Parses BVH content; {@code sourceName} is used in messages. Names are decoded as UTF-8 (a
     * byte order mark is skipped), or as ISO-8859-1 where they are not valid UTF-8.
     */
    public static BvhFile parse(String sourceName, byte[] bytes) {
        return parse(sourceName, bytes, PositionReading.AUTO);
    }

    /** {@link #parse(String, byte[])}, the position channels below the roots read by {@code reading}. */
    public static BvhFile parse(String sourceName, byte[] bytes, PositionReading reading) {
        Parser parser = new Parser(sourceName, bytes, byteOrderMarkLength(bytes));
        parser.reading = reading;
        return parser.parse();
    }

    /** Parses BVH text; {@code sourceName} is used in messages. */
    public static BvhFile parse(String sourceName, String text) {
        return parse(sourceName, text.getBytes(StandardCharsets.UTF_8));
    }

    /**
     * The largest OFFSET or position value accepted: {@value}, so that a squared distance of such
     * values (3 × 1e300) stays finite.
     */
    public static final double MAX_LENGTH = 1e150;

    /** 10^0 to 10^15, exact doubles. */
    private static final double[] POWERS_OF_TEN = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
        1e12, 1e13, 1e14, 1e15};

    /** One pass over the bytes; not reusable. */
    private static final class Parser {
        /** Stop after the hierarchy (the MOTION section may be absent). */
        boolean skeletonOnly;
        /** How position channels below the roots are read. */
        PositionReading reading = PositionReading.AUTO;
        private static final int MAX_CHANNELS = 6;

        private final String source;
        private final byte[] b;
        private final int n;
        private final List<String> warnings = new ArrayList<>();
        private final BvhNumbers numbers = new BvhNumbers();
        private final Skeleton.Builder builder = Skeleton.builder();
        /** First line of each joint name, to report names used twice. */
        private final Map<String, List<Integer>> nameLines = new LinkedHashMap<>();
        /** The file's values of the position channels {@link #reading} adds to the OFFSET. */
        private AddedPositions addedPositions = AddedPositions.NONE;
        /** The line of each joint's name, by vertex. */
        private final Map<Integer, Integer> jointLines = new LinkedHashMap<>();

        /** Next unread byte. */
        private int pos;
        /** 1-based line of {@link #pos}. */
        private int line = 1;
        /** The current token: {@code b[tokStart, tokEnd)} on line {@code tokLine}. */
        private int tokStart;
        private int tokEnd;
        private int tokLine;

        Parser(String source, byte[] bytes, int start) {
            this.source = source;
            this.b = bytes;
            this.n = bytes.length;
            this.pos = start;
        }

        // ---------------------------------------------------------------- messages

        private BvhFormatException error(int atLine, String message) {
            return new BvhFormatException(source, atLine, message);
        }

        private void warn(int atLine, String message) {
            warnings.add(source + ":" + atLine + ": " + message);
        }

        /** The current token quoted for a message, or "the end of the file". */
        private String found(boolean present) {
            return present ? quote(text(tokStart, tokEnd)) : "the end of the file";
        }

        private static String quote(String s) {
            StringBuilder q = new StringBuilder("\"");
            int count = 0;
            for (int i = 0; i < s.length(); i = s.offsetByCodePoints(i, 1)) {
                if (count++ == 40) {
                    q.append('…');
                    break;
                }
                int c = s.codePointAt(i);
                if (c < 0x20 || c == 0x7F || (c >= 0x80 && c < 0xA0) || c == 0xFFFD) {
                    q.append(String.format(Locale.ROOT, "\\x%02X", c & 0xFF));
                } else {
                    q.appendCodePoint(c);
                }
            }
            return q.append('"').toString();
        }

        /** Decodes {@code b[from, to)} as UTF-8, or ISO-8859-1 where it is not valid UTF-8. */
        private String text(int from, int to) {
            if (isAscii(from, to)) {
                return new String(b, from, to - from, StandardCharsets.ISO_8859_1);
            }
            try {
                return StandardCharsets.UTF_8.newDecoder()
                        .onMalformedInput(CodingErrorAction.REPORT)
                        .onUnmappableCharacter(CodingErrorAction.REPORT)
                        .decode(ByteBuffer.wrap(b, from, to - from)).toString();
            } catch (CharacterCodingException e) {
                return new String(b, from, to - from, StandardCharsets.ISO_8859_1);
            }
        }

        /** Whether {@code b[from, to)} is ASCII, which UTF-8 and ISO-8859-1 both read as itself. */
        private boolean isAscii(int from, int to) {
            for (int i = from; i < to; i++) {
                if (b[i] < 0) {
                    return false;
                }
            }
            return true;
        }

        // ---------------------------------------------------------------- tokens

        /** A blank: any byte from 0 to 0x20 but a line break (space, tab, control characters). */
        private static boolean isSpace(int c) {
            return (c & 0xFF) <= ' ' && c != '\n' && c != '\r';
        }

        private static boolean isBreak(int c) {
            return c == '\n' || c == '\r';
        }

        /** Steps over one line break at {@link #pos} (CR, LF or CRLF). */
        private void skipBreak() {
            if (b[pos] == '\r' && pos + 1 < n && b[pos + 1] == '\n') {
                pos++;
            }
            pos++;
            line++;
        }

        /** Advances to the next token; false at the end of the file. */
        private boolean next() {
            while (pos < n) {
                int c = b[pos];
                if (isSpace(c)) {
                    pos++;
                } else if (isBreak(c)) {
                    skipBreak();
                } else {
                    break;
                }
            }
            if (pos >= n) {
                tokStart = tokEnd = n;
                // the last line of the file, not the empty one after its final line break
                tokLine = n > 0 && isBreak(b[n - 1]) && line > 1 ? line - 1 : line;
                return false;
            }
            tokStart = pos;
            tokLine = line;
            if (b[pos] == '{' || b[pos] == '}') {
                pos++;
            } else {
                while (pos < n && !isSpace(b[pos]) && !isBreak(b[pos]) && b[pos] != '{' && b[pos] != '}') {
                    pos++;
                }
            }
            tokEnd = pos;
            return true;
        }

        /** Whether the current token is {@code word}, ignoring ASCII case. */
        private boolean is(String word) {
            if (tokEnd - tokStart != word.length()) {
                return false;
            }
            for (int i = 0; i < word.length(); i++) {
                int c = b[tokStart + i];
                int w = word.charAt(i);
                if (c != w) {
                    int lower = c | 0x20;
                    if (lower != (w | 0x20) || lower < 'a' || lower > 'z') {
                        return false;
                    }
                }
            }
            return true;
        }

        /** Whether the next token is on the current line (peeks without consuming). */
        private boolean moreOnLine() {
            int i = pos;
            while (i < n && isSpace(b[i])) {
                i++;
            }
            return i < n && !isBreak(b[i]);
        }

        /**
         * The rest of the current line after the last token, up to a brace or the line end, with
         * surrounding blanks removed; the brace is left unread.
         */
        private String restOfLine() {
            while (pos < n && isSpace(b[pos])) {
                pos++;
            }
            int from = pos;
            while (pos < n && !isBreak(b[pos]) && b[pos] != '{' && b[pos] != '}') {
                pos++;
            }
            int to = pos;
            while (to > from && isSpace(b[to - 1])) {
                to--;
            }
            return text(from, to);
        }

        // ---------------------------------------------------------------- hierarchy

        BvhFile parse() {
            if (!next()) {
                throw error(tokLine, "expected HIERARCHY, found the end of the file"
                        + (n == 0 ? " (the file is empty)" : " (the file holds only blanks)"));
            }
            if (!is("HIERARCHY")) {
                throw error(tokLine, "expected HIERARCHY, found " + found(true));
            }
            int roots = 0;
            while (true) {
                boolean present = next();
                if (present && (is("ROOT") || is("JOINT"))) {
                    if (is("JOINT")) {
                        warn(tokLine, "expected ROOT, found \"JOINT\"; read as ROOT");
                    }
                    readTree();
                    roots++;
                } else if (roots > 0 && skeletonOnly && (!present || is("MOTION"))) {
                    reportDuplicateNames();
                    Skeleton skeleton = builder.build();
                    return new BvhFile(Motion.ofOwned(skeleton, 1, 0, new double[0]), 0, warnings);
                } else if (present && is("MOTION") && roots > 0) {
                    break;
                } else if (present && is("HIERARCHY") && roots > 0) {
                    throw error(tokLine, "expected MOTION, found a second \"HIERARCHY\" "
                            + "(one skeleton per file is supported)");
                } else if (roots == 0) {
                    throw error(tokLine, "expected ROOT, found " + found(present));
                } else {
                    throw error(tokLine, "expected ROOT or MOTION after the hierarchy, found " + found(present));
                }
            }
            reportDuplicateNames();
            return readMotion(builder.build());
        }

        /** An open joint while reading the tree. */
        private record Open(int vertex, String name, int line) {
        }

        /** Reads a ROOT (the keyword is the current token) and everything inside it. */
        private void readTree() {
            List<Open> stack = new ArrayList<>();
            stack.add(readJointHead(-1));
            while (!stack.isEmpty()) {
                Open top = stack.get(stack.size() - 1);
                boolean present = next();
                if (present && is("}")) {
                    stack.remove(stack.size() - 1);
                } else if (present && is("JOINT")) {
                    stack.add(readJointHead(top.vertex()));
                } else if (present && is("End")) {
                    readEndSite(top);
                } else if (!present) {
                    throw error(tokLine, "expected } closing joint \"" + top.name() + "\" (opened at line "
                            + top.line() + "), found the end of the file");
                } else {
                    throw error(tokLine, "expected JOINT, End Site or } in joint \"" + top.name()
                            + "\", found " + found(true));
                }
            }
        }

        /** After ROOT or JOINT: name, {, OFFSET, CHANNELS; adds the joint. */
        private Open readJointHead(int parent) {
            String keyword = text(tokStart, tokEnd);
            int headLine = tokLine;
            String name = restOfLine();
            if (name.isEmpty()) {
                boolean present = next();
                throw error(headLine, "expected a joint name after " + keyword + ", found " + found(present));
            }
            expectOpenBrace(keyword + " " + name);
            double[] offset = readOffset("\"" + name + "\"");
            boolean present = next();
            if (!present || !is("CHANNELS")) {
                throw error(tokLine, "expected CHANNELS of \"" + name + "\", found " + found(present));
            }
            List<Channel> channels = readChannels(name);
            int v = builder.addJoint(name, parent, offset[0], offset[1], offset[2], channels);
            nameLines.computeIfAbsent(name, k -> new ArrayList<>()).add(headLine);
            jointLines.put(v, headLine);
            return new Open(v, name, headLine);
        }

        private void expectOpenBrace(String what) {
            boolean present = next();
            if (!present || !is("{")) {
                throw error(tokLine, "expected { after " + what + ", found " + found(present));
            }
        }

        private double[] readOffset(String of) {
            boolean present = next();
            if (!present || !is("OFFSET")) {
                throw error(tokLine, "expected OFFSET of " + of + ", found " + found(present));
            }
            double[] offset = new double[3];
            for (int a = 0; a < 3; a++) {
                present = next();
                double v = present ? numbers.parse(b, tokStart, tokEnd) : Double.NaN;
                if (!Double.isFinite(v)) {
                    throw error(tokLine, "expected 3 numbers after OFFSET of " + of + ", found "
                            + (a == 0 ? "" : a + (a == 1 ? " number" : " numbers") + " and then ") + found(present));
                }
                if (Math.abs(v) > MAX_LENGTH) {
                    throw error(tokLine, "expected OFFSET values of " + of + " within ±1e150"
                            + " (distances square them), found " + text(tokStart, tokEnd));
                }
                offset[a] = v;
            }
            return offset;
        }

        /**
         * After CHANNELS: the count and that many channel names (normally on the CHANNELS line);
         * a further channel name on the same line is an error.
         */
        private List<Channel> readChannels(String name) {
            int channelsLine = tokLine;
            boolean present = next();
            int count = present ? smallCount() : -1;
            if (count < 0) {
                throw error(present ? tokLine : channelsLine, "expected a channel count (0 to " + MAX_CHANNELS
                        + ") after CHANNELS of \"" + name + "\", found " + found(present));
            }
            List<Channel> channels = new ArrayList<>(count);
            for (int k = 0; k < count; k++) {
                present = next();
                if (!present || !isChannel()) {
                    if (!present || isStructure()) {
                        throw error(channelsLine, "expected " + names(count) + " after CHANNELS "
                                + count + " of \"" + name + "\", found " + k);
                    }
                    throw error(tokLine, "expected a channel name (Xposition, Yposition, Zposition, Xrotation, "
                            + "Yrotation, Zrotation) in CHANNELS of \"" + name + "\", found " + found(true));
                }
                Channel c = channel();
                if (channels.contains(c)) {
                    throw error(tokLine, "expected each channel once in CHANNELS of \"" + name + "\", found "
                            + c.bvhName() + " twice");
                }
                channels.add(c);
            }
            if (moreOnLine()) {
                int lastLine = tokLine;
                int unread = pos;
                next();
                if (tokLine == lastLine && isChannel()) {
                    int more = count + 1;
                    while (moreOnLine()) {
                        next();
                        if (!isChannel()) {
                            break;
                        }
                        more++;
                    }
                    throw error(channelsLine, "expected " + names(count) + " after CHANNELS " + count
                            + " of \"" + name + "\", found " + more);
                }
                pos = unread;
            }
            return channels;
        }

        /** Whether the current token is a brace or a hierarchy keyword. */
        private boolean isStructure() {
            return is("{") || is("}") || is("JOINT") || is("End") || is("ROOT") || is("OFFSET")
                    || is("CHANNELS") || is("MOTION") || is("HIERARCHY");
        }

        /** The current token as a count 0..6, or -1. */
        private int smallCount() {
            if (tokEnd - tokStart != 1 || b[tokStart] < '0' || b[tokStart] > '0' + MAX_CHANNELS) {
                return -1;
            }
            return b[tokStart] - '0';
        }

        /** Whether the current token is a channel name. */
        private boolean isChannel() {
            for (Channel c : CHANNELS) {
                if (is(c.bvhName())) {
                    return true;
                }
            }
            return false;
        }

        /** The channel the current token names; call only when {@link #isChannel()}. */
        private Channel channel() {
            for (Channel c : CHANNELS) {
                if (is(c.bvhName())) {
                    return c;
                }
            }
            throw new IllegalStateException("not a channel name at line " + tokLine);
        }

        private static final Channel[] CHANNELS = Channel.values();

        /** After End: Site [name] { OFFSET x y z [CHANNELS 0] }. */
        private void readEndSite(Open parent) {
            int endLine = tokLine;
            boolean present = next();
            if (!present || tokLine != endLine || !is("Site")) {
                throw error(endLine, "expected Site after End in joint \"" + parent.name() + "\", found "
                        + (present && tokLine == endLine ? found(true) : "the end of the line"));
            }
            String name = restOfLine();
            if (!name.isEmpty()) {
                warn(endLine, "expected { after End Site, found the name " + quote(name)
                        + "; the name is dropped");
            }
            expectOpenBrace("End Site");
            String of = "the End Site of \"" + parent.name() + "\"";
            double[] offset = readOffset(of);
            present = next();
            if (present && is("CHANNELS")) {
                int channelsLine = tokLine;
                boolean count = next() && tokLine == channelsLine;
                if (!count || !is("0") || moreOnLine() && !peekBrace()) {
                    throw error(channelsLine, "expected CHANNELS 0 in " + of + " (an End Site has no channels), found "
                            + (count ? found(true) : "nothing"));
                }
                present = next();
            }
            if (!present || !is("}")) {
                throw error(tokLine, "expected } closing " + of + ", found " + found(present));
            }
            builder.addEndSite(parent.vertex(), offset[0], offset[1], offset[2]);
        }

        private boolean peekBrace() {
            int i = pos;
            while (i < n && isSpace(b[i])) {
                i++;
            }
            return i < n && (b[i] == '{' || b[i] == '}');
        }

        private void reportDuplicateNames() {
            for (Map.Entry<String, List<Integer>> e : nameLines.entrySet()) {
                List<Integer> lines = e.getValue();
                if (lines.size() > 1) {
                    warn(lines.get(1), "expected unique joint names, found " + quote(e.getKey()) + " "
                            + lines.size() + " times (first at line " + lines.get(0)
                            + "); kept, a name selects the first of them");
                }
            }
        }

        // ---------------------------------------------------------------- motion

        private BvhFile readMotion(Skeleton skeleton) {
            int motionLine = tokLine;
            // Frames: N
            boolean present = next();
            if (!present || !startsWithIgnoreCase("Frames")) {
                throw error(present ? tokLine : motionLine, "expected Frames: after MOTION, found " + found(present));
            }
            int framesLine = tokLine;
            int colon = tokStart + "Frames".length();
            int countFrom;
            int countTo;
            if (colon < tokEnd && b[colon] == ':' && colon + 1 < tokEnd) {
                countFrom = colon + 1;
                countTo = tokEnd;
            } else if (colon + 1 == tokEnd && b[colon] == ':') {
                if (!moreOnLine()) {
                    throw error(framesLine, "expected a frame count after Frames:, found nothing");
                }
                next();
                countFrom = tokStart;
                countTo = tokEnd;
            } else {
                throw error(framesLine, "expected Frames: after MOTION, found " + found(true));
            }
            long declared = wholeNumber(countFrom, countTo);
            if (declared < 0) {
                throw error(framesLine, "expected a frame count (a whole number >= 0) after Frames:, found "
                        + quote(text(countFrom, countTo)));
            }
            endOfLine(framesLine, "after the frame count");
            // Frame Time: T
            present = next();
            int timeLine = tokLine;
            if (!present || !is("Frame") || !moreOnLine()) {
                throw error(present ? timeLine : framesLine, "expected Frame Time: after Frames:, found "
                        + found(present));
            }
            next();
            int timeFrom;
            if (startsWithIgnoreCase("Time:") && tokEnd > tokStart + 5) {
                timeFrom = tokStart + 5;
            } else if (is("Time:")) {
                if (!moreOnLine()) {
                    throw error(timeLine, "expected a frame time after Frame Time:, found nothing");
                }
                next();
                timeFrom = tokStart;
            } else {
                throw error(timeLine, "expected Frame Time: after Frames:, found \"Frame " + text(tokStart, tokEnd) + "\"");
            }
            double frameTime = numbers.parse(b, timeFrom, tokEnd);
            if (!Double.isFinite(frameTime) || frameTime <= 0) {
                throw error(timeLine, "expected a frame time in seconds (a number > 0) after Frame Time:, found "
                        + quote(text(timeFrom, tokEnd)));
            }
            endOfLine(timeLine, "after the frame time");
            return readRows(skeleton, frameTime, declared, framesLine);
        }

        private boolean startsWithIgnoreCase(String prefix) {
            if (tokEnd - tokStart < prefix.length()) {
                return false;
            }
            int saved = tokEnd;
            tokEnd = tokStart + prefix.length();
            boolean match = is(prefix);
            tokEnd = saved;
            return match;
        }

        /** Digits only, saturating at Long.MAX_VALUE; -1 when not a whole number. */
        private long wholeNumber(int from, int to) {
            int i = from;
            if (i < to && b[i] == '+') {
                i++;
            }
            if (i == to) {
                return -1;
            }
            long v = 0;
            for (; i < to; i++) {
                if (b[i] < '0' || b[i] > '9') {
                    return -1;
                }
                v = v > (Long.MAX_VALUE - 9) / 10 ? Long.MAX_VALUE : v * 10 + (b[i] - '0');
            }
            return v;
        }

        private void endOfLine(int atLine, String where) {
            if (moreOnLine()) {
                next();
                throw error(atLine, "expected the end of the line " + where + ", found " + found(true));
            }
        }

        private static int vertexOfColumn(Skeleton skeleton, int column) {
            int v = 0;
            while (v + 1 < skeleton.vertexCount() && skeleton.channelStart(v + 1) <= column) {
                v++;
            }
            return v;
        }

        private BvhFile readRows(Skeleton skeleton, double frameTime, long declared, int framesLine) {
            int columns = skeleton.channelCount();
            boolean[] rotation = new boolean[columns];
            for (int v = 0; v < skeleton.vertexCount(); v++) {
                for (int k = 0; k < skeleton.channelCount(v); k++) {
                    rotation[skeleton.channelStart(v) + k] = skeleton.channel(v, k).isRotation();
                }
            }
            // every value takes at least two bytes (a digit and a separator): this bounds the rows
            long possibleRows = columns == 0 ? 0 : (n - pos) / (2L * columns) + 1;
            long capacityRows = Math.max(1, Math.min(Math.min(declared, possibleRows), 1 << 16));
            double[] values = new double[(int) (capacityRows * Math.max(columns, 1))];
            int rows = 0;
            int decimals = 0;
            int plainDecimals = 0;
            ExponentValues.Builder exponents = new ExponentValues.Builder();
            int firstRowLine = 0;
            final byte[] s = b;
            final BvhNumbers num = numbers;
            final int end = n;
            int p = pos;
            int ln = line;
            // p is on the Frame Time line, after the frame time (only blanks remain on that line)
            while (p < end) {
                int base = rows * columns;
                if (base + columns > values.length) {
                    if ((long) base + columns > Integer.MAX_VALUE - 16) {
                        throw error(ln, "expected at most " + (Integer.MAX_VALUE - 16)
                                + " motion values, found more");
                    }
                    values = Arrays.copyOf(values, grow(values.length, base + columns));
                }
                int count = 0;
                while (true) {
                    byte c = 0;
                    while (p < end && ((c = s[p]) & 0xFF) <= ' ' && c != '\n' && c != '\r') {
                        p++;
                    }
                    if (p >= end || c == '\n' || c == '\r') {
                        break;
                    }
                    int start = p;
                    if (count < columns) {
                        // fast path, inline: [-]digits[.digits] with at most 15 digits, which
                        // BvhNumbers would read the same way (Clinger: both operands exact)
                        int q = p;
                        boolean negative = s[q] == '-';
                        if (negative) {
                            q++;
                        }
                        long mantissa = 0;
                        int digitsFrom = q;
                        int d;
                        while (q < end && (d = s[q] - '0') >= 0 && d <= 9) {
                            mantissa = mantissa * 10 + d;
                            q++;
                        }
                        int digits = q - digitsFrom;
                        int places = 0;
                        if (q < end && s[q] == '.') {
                            q++;
                            int fractionFrom = q;
                            while (q < end && (d = s[q] - '0') >= 0 && d <= 9) {
                                mantissa = mantissa * 10 + d;
                                q++;
                            }
                            places = q - fractionFrom;
                            digits += places;
                        }
                        double v;
                        if (digits > 0 && digits <= 15 && (q == end || BvhNumbers.isSeparator(s[q]))) {
                            v = mantissa / POWERS_OF_TEN[places];
                            if (negative) {
                                v = -v;
                            }
                            p = q;
                            if (places > plainDecimals) {
                                plainDecimals = places;
                            }
                        } else {
                            v = num.parseToken(s, p, end);
                            p = num.end();
                            places = num.places();
                            if (!Double.isFinite(v)) {
                                throw error(ln, "frame " + (rows + 1) + ", value " + (count + 1)
                                        + ": expected a finite decimal number, found " + quote(text(start, p)));
                            }
                            if (!rotation[count] && Math.abs(v) > MAX_LENGTH) {
                                throw error(ln, "frame " + (rows + 1) + ", value " + (count + 1) + " (a position of "
                                        + skeleton.name(vertexOfColumn(skeleton, count)) + "): expected a position within ±1e150"
                                        + " (distances square them), found " + quote(text(start, p)));
                            }
                            if (hasExponent(s, start, p)) {
                                exponents.add(base + count, s, start, p);
                            } else if (places > plainDecimals) {
                                plainDecimals = places;
                            }
                        }
                        values[base + count] = rotation[count] ? Math.toRadians(v) : v;
                        if (places > decimals) {
                            decimals = places;
                        }
                    } else {
                        while (p < end && !BvhNumbers.isSeparator(s[p])) {
                            p++;
                        }
                    }
                    count++;
                }
                if (count != 0) {
                    if (count != columns) {
                        throw error(ln, "frame " + (rows + 1) + " has " + count + " values, expected "
                                + columns + " (sum of CHANNELS)");
                    }
                    if (rows == 0) {
                        firstRowLine = ln;
                    }
                    rows++;
                }
                // step over the line break (CR, LF or CRLF)
                if (p < end) {
                    if (s[p] == '\r' && p + 1 < end && s[p + 1] == '\n') {
                        p++;
                    }
                    p++;
                    ln++;
                }
            }
            if (rows != declared) {
                warn(rows == 0 ? framesLine : firstRowLine, "expected " + rowsText(declared) + " (Frames: " + declared
                        + "), found " + rows + "; the " + rowsText(rows) + " found are used");
            }
            double[] exact = values.length == rows * columns ? values : Arrays.copyOf(values, rows * columns);
            Motion motion = Motion.ofOwned(addOffsets(skeleton, exact, rows), frameTime, rows, exact);
            return new BvhFile(motion, Math.min(decimals, BvhWriter.MAX_DECIMALS), warnings,
                    Math.min(plainDecimals, BvhWriter.MAX_DECIMALS), exponents.build(), addedPositions);
        }

        /**
         * {@link #reading}'s skeleton: the joints it reads as {@link PositionReading#ADD} marked, their
         * values kept in {@link #addedPositions} and their OFFSET components added to {@code values}
         * (the file's) so that these hold translations, and under {@link PositionReading#AUTO} a
         * warning naming how many.
         */
        private Skeleton addOffsets(Skeleton skeleton, double[] values, int rows) {
            boolean[] added = reading.addedJoints(skeleton, values, rows);
            addedPositions = AddedPositions.of(skeleton, added, values, rows);
            int count = 0;
            int first = -1;
            double largest = 0;
            int width = skeleton.channelCount();
            for (int v = 0; v < added.length; v++) {
                if (!added[v]) {
                    continue;
                }
                count++;
                first = first < 0 ? v : first;
                largest = Math.max(largest, PositionReading.largestRatio(skeleton, v, rows, (t, c) -> values[t * width + c]));
                for (int k = 0; k < skeleton.channelCount(v); k++) {
                    Channel c = skeleton.channel(v, k);
                    if (!c.isRotation()) {
                        double o = skeleton.offset(v, c.axis());
                        for (int t = 0, column = skeleton.channelStart(v) + k; t < rows; t++) {
                            values[t * width + column] += o;
                        }
                    }
                }
            }
            if (count == 0) {
                return skeleton;
            }
            if (reading == PositionReading.AUTO) {
                warn(jointLines.get(first), String.format(Locale.ROOT, "%d %s below the root (%s%s) %s position"
                        + " channels near 0 in every frame (at most %.2g of the OFFSET) and a non-zero OFFSET; %s",
                        count, count == 1 ? "joint" : "joints", skeleton.name(first), count == 1 ? "" : " first", count == 1 ? "has" : "have",
                        largest, PositionReading.ADDED));
            }
            return skeleton.withPositionsAddedToOffset(added);
        }

        private static boolean hasExponent(byte[] s, int from, int to) {
            for (int i = from; i < to; i++) {
                if (s[i] == 'e' || s[i] == 'E') {
                    return true;
                }
            }
            return false;
        }

        private static String names(int count) {
            return count + (count == 1 ? " channel name" : " channel names");
        }

        private static String rowsText(long count) {
            return count + (count == 1 ? " row" : " rows");
        }

        private static int grow(int length, int needed) {
            long doubled = Math.max(2L * length, needed);
            if (doubled > Integer.MAX_VALUE - 16) {
                return Integer.MAX_VALUE - 16;
            }
            return (int) doubled;
        }
    }
}
