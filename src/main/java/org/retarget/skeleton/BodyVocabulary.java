package org.retarget.skeleton;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.regex.Pattern;

/**
 * The project's one body-part vocabulary, parsed from {@code body-parts.tsv} (next to this class):
 * how joint names are normalised, which tokens mark a side or a helper joint, the patterns that
 * recognise a limb's middle joint, wrist, ankle and head, and the {@code --scale} bone groups.
 * {@link BodyMap} (landmarks and sides), {@link BoneGroups} and {@link Correspondence} read it.
 */
final class BodyVocabulary {
    static final BodyVocabulary TABLE = load();

    final Set<String> drop = new HashSet<>();
    final Set<String> left = new HashSet<>();
    final Set<String> right = new HashSet<>();
    final Set<String> helper = new HashSet<>();
    final Set<String> stemIgnore = new HashSet<>();
    final Map<String, Pattern> patterns = new LinkedHashMap<>();
    final Map<String, String[]> groups = new LinkedHashMap<>();
    /**
     * Names seen so far (a batch's rigs repeat their joint names), each cache emptied when it holds
     * {@link #CACHE_LIMIT} entries: {@link #tokens} of a name without its namespace, and per landmark
     * whether a normalised name is {@link #namedLike} it.
     */
    private final Map<String, List<String>> tokensOf = new ConcurrentHashMap<>();
    private final Map<String, Map<String, Boolean>> landmarkMatches = new ConcurrentHashMap<>();
    static final int CACHE_LIMIT = 1 << 16;

    private BodyVocabulary() {
    }

    /**
     * The tokens of a joint name: the part after the last {@code ':'} (any namespace), split at
     * non-alphanumerics and camelCase humps, lower-cased, leading zeros of all-digit tokens dropped
     * ({@code index_01 → index 1}); side and prefix tokens are kept ({@link #drop} says which to ignore).
     */
    static List<String> rawTokens(String name) {
        String s = name.substring(name.lastIndexOf(':') + 1);
        List<String> tokens = new ArrayList<>();
        int from = -1;
        for (int i = 0; i < s.length(); i++) {
            if (!isAlphanumeric(s.charAt(i))) {
                if (from >= 0) {
                    tokens.add(token(s, from, i));
                    from = -1;
                }
            } else if (from < 0) {
                from = i;
            } else if (humpBefore(s, i)) {
                tokens.add(token(s, from, i));
                from = i;
            }
        }
        if (from >= 0) {
            tokens.add(token(s, from, s.length()));
        }
        return tokens;
    }

    private static boolean isAlphanumeric(char c) {
        return c >= 'a' && c <= 'z' || c >= 'A' && c <= 'Z' || c >= '0' && c <= '9';
    }

    private static boolean isUpper(char c) {
        return c >= 'A' && c <= 'Z';
    }

    /**
     * A camelCase hump between {@code s[i-1]} and {@code s[i]}, both alphanumeric: a lower-case
     * letter or digit before a capital ({@code foreArm}), or a capital before a capital that starts
     * a word ({@code HTMLParser → HTML Parser}).
     */
    private static boolean humpBefore(String s, int i) {
        char before = s.charAt(i - 1);
        char c = s.charAt(i);
        if (!isUpper(c)) {
            return false;
        }
        if (!isUpper(before)) {
            return true;
        }
        return i + 1 < s.length() && s.charAt(i + 1) >= 'a' && s.charAt(i + 1) <= 'z';
    }

    /** {@code s[from, to)} lower-cased, without the leading zeros of an all-digit token that has them. */
    private static String token(String s, int from, int to) {
        String t = s.substring(from, to).toLowerCase(Locale.ROOT);
        if (t.length() < 2 || t.charAt(0) != '0') {
            return t;
        }
        int zeros = 0;
        for (int i = 0; i < t.length(); i++) {
            char c = t.charAt(i);
            if (c < '0' || c > '9') {
                return t;
            }
            if (c == '0' && zeros == i) {
                zeros++;
            }
        }
        return t.substring(zeros);
    }

    /** {@link #rawTokens} without side, prefix and namespace tokens (unmodifiable). */
    List<String> tokens(String name) {
        return bounded(tokensOf).computeIfAbsent(name.substring(name.lastIndexOf(':') + 1), this::kept);
    }

    /** How many names {@link #tokens} holds now (at most {@link #CACHE_LIMIT}). */
    int cachedNames() {
        return tokensOf.size();
    }

    private static <V> Map<String, V> bounded(Map<String, V> cache) {
        if (cache.size() >= CACHE_LIMIT) {
            cache.clear();
        }
        return cache;
    }

    private List<String> kept(String name) {
        List<String> out = new ArrayList<>();
        for (String t : rawTokens(name)) {
            if (!drop.contains(t) && !left.contains(t) && !right.contains(t)) {
                out.add(t);
            }
        }
        return List.copyOf(out);
    }

    /** Whether the landmark's pattern matches the whole normalised name {@code normal}. */
    boolean namedLike(String landmark, String normal) {
        return bounded(landmarkMatches.computeIfAbsent(landmark, k -> new ConcurrentHashMap<>()))
                .computeIfAbsent(normal, n -> patterns.get(landmark).matcher(n).matches());
    }

    /** The normalised name: {@link #tokens} joined, e.g. {@code mixamorig1:LeftForeArm → forearm}. */
    String normalise(String name) {
        return String.join("", tokens(name));
    }

    /** +1 when a token of the name marks the left side, −1 the right, 0 when none or both do. */
    int side(String name) {
        boolean l = false;
        boolean r = false;
        for (String t : rawTokens(name)) {
            l |= left.contains(t);
            r |= right.contains(t);
        }
        return l == r ? 0 : l ? 1 : -1;
    }

    private static BodyVocabulary load() {
        BodyVocabulary t = new BodyVocabulary();
        try (InputStream in = BodyVocabulary.class.getResourceAsStream("body-parts.tsv")) {
            if (in == null) {
                throw new IllegalStateException("body-parts.tsv is missing from the class path");
            }
            BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                if (line.isBlank() || line.startsWith("#")) {
                    continue;
                }
                String[] f = line.split("\t");
                switch (f[0]) {
                    case "tokens" -> {
                        Set<String> target = switch (f[1]) {
                            case "drop" -> t.drop;
                            case "left" -> t.left;
                            case "right" -> t.right;
                            case "helper" -> t.helper;
                            case "stem-ignore" -> t.stemIgnore;
                            default -> throw new IllegalStateException("body-parts.tsv: tokens " + f[1]);
                        };
                        target.addAll(Arrays.asList(f[2].trim().split(" +")));
                    }
                    case "pattern" -> t.patterns.put(f[1], Pattern.compile(f[2]));
                    case "group" -> t.groups.put(f[1], Arrays.copyOfRange(f, 2, f.length));
                    default -> throw new IllegalStateException("body-parts.tsv: unknown line " + line);
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return t;
    }
}
