package org.retarget.bvh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.util.Locale;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.retarget.skeleton.Motion;

/**
 * Golden files for the writer (hierarchy, names, order, channel lists, frame time; values with the
 * file's precision and with 2 places) and properties of value formatting.
 */
class BvhWriterTest {

    private static String golden(String name) {
        return new String(BvhReaderMalformedTest.resource("/bvh/golden/" + name), StandardCharsets.UTF_8);
    }

    private static String write(Motion motion, int decimals) throws IOException {
        StringWriter out = new StringWriter();
        BvhWriter.withDecimals(decimals).write(motion, out);
        return out.toString();
    }

    @Test
    void writesTheGoldenFileWithTheFilesPrecision() throws IOException {
        BvhFile in = BvhReader.parse("input.bvh", BvhReaderMalformedTest.resource("/bvh/golden/input.bvh"));
        assertEquals(6, in.valueDecimals());
        assertEquals(golden("expected-6-decimals.bvh"), write(in.motion(), in.valueDecimals()));
    }

    @Test
    void unchangedValuesKeepTheirTextWhenAnotherValueRaisesThePlaces() throws IOException {
        // one value written with an exponent asks for 21 places; the others must not come out as the
        // degree conversion's neighbour (7.29204 as 7.292039999999999)
        String text = new String(BvhReaderMalformedTest.resource("/bvh/valid.bvh"), java.nio.charset.StandardCharsets.UTF_8)
                .replace("1 90 0 10 20 30 5 5 5", "1 90 0 7.29204 20.5 -33.333 5 1.5e-20 0.1");
        BvhFile in = BvhReader.parse("in.bvh", text);
        assertEquals(21, in.valueDecimals());
        String out = write(in.motion(), in.valueDecimals());
        assertTrue(out.endsWith("\n1 90 0 7.29204 20.5 -33.333 5 0.000000000000000000015 0.1\n"), out);
    }

    @Test
    void roundsToFewerPlacesWhenAsked() throws IOException {
        BvhFile in = BvhReader.parse("input.bvh", BvhReaderMalformedTest.resource("/bvh/golden/input.bvh"));
        assertEquals(golden("expected-2-decimals.bvh"), write(in.motion(), 2));
    }

    @Test
    void ignoresTheDefaultLocale() throws IOException {
        Locale saved = Locale.getDefault();
        try {
            Locale.setDefault(Locale.GERMANY);
            BvhFile in = BvhReader.parse("input.bvh", BvhReaderMalformedTest.resource("/bvh/golden/input.bvh"));
            assertEquals(golden("expected-6-decimals.bvh"), write(in.motion(), 6));
        } finally {
            Locale.setDefault(saved);
        }
    }

    @Test
    void theStreamWriterWritesTheSameTextAsUtf8() throws IOException {
        BvhFile in = BvhReader.parse("input.bvh", BvhReaderMalformedTest.resource("/bvh/golden/input.bvh"));
        String renamed = golden("expected-6-decimals.bvh").replace("JOINT Leg.L", "JOINT Jambe_gauche_\u00e9");
        Motion motion = BvhReader.parse("renamed.bvh", renamed).motion();
        java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
        BvhWriter.withDecimals(6).write(motion, bytes);
        assertEquals(renamed, bytes.toString(StandardCharsets.UTF_8));
        assertEquals(write(in.motion(), 6), write(in.motion(), 6));
    }

    @Test
    void rejectsAPrecisionOutOfRange() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> BvhWriter.withDecimals(-1));
        assertEquals("decimals must be in 0..340, was -1", e.getMessage());
    }

    @Test
    void writesTinyAndNegativeZeroValuesInPlainNotation() {
        StringBuilder b = new StringBuilder();
        BvhWriter.appendValue(b, 1.55301e-18, false, 23);
        b.append(' ');
        BvhWriter.appendValue(b, -0.0, true, 6);
        b.append(' ');
        BvhWriter.appendValue(b, Double.MIN_VALUE, false, BvhWriter.MAX_DECIMALS);
        String[] parts = b.toString().split(" ");
        assertEquals("0.00000000000000000155301", parts[0]);
        assertEquals("-0", parts[1]);
        assertEquals(Double.MIN_VALUE, Double.parseDouble(parts[2]));
        assertEquals(-1, parts[2].indexOf('E'));
    }

    /** A decimal with at most {@code places} places reads back bit-identically, as a rotation too. */
    @Property(tries = 3000)
    void aValueWithAtMostThePlacesSurvives(@ForAll @DoubleRange(min = -1e5, max = 1e5) double raw,
            @ForAll @IntRange(min = 0, max = 17) int places, @ForAll @IntRange(min = 0, max = 4) int extra) {
        String text = new java.math.BigDecimal(raw).setScale(places, java.math.RoundingMode.HALF_EVEN).toPlainString();
        double read = Double.parseDouble(text);
        for (boolean rotation : new boolean[] {false, true}) {
            double stored = rotation ? Math.toRadians(read) : read;
            StringBuilder b = new StringBuilder();
            BvhWriter.appendValue(b, stored, rotation, places + extra);
            double back = Double.parseDouble(b.toString());
            assertEquals(Double.doubleToRawLongBits(stored),
                    Double.doubleToRawLongBits(rotation ? Math.toRadians(back) : back), text + " written as " + b);
        }
    }

    /** With fewer places the value is rounded to that grid (within half a unit of the last place). */
    @Property(tries = 1000)
    void roundsToTheRequestedPlaces(@ForAll @DoubleRange(min = -1e4, max = 1e4) double x,
            @ForAll @IntRange(min = 0, max = 8) int places) {
        StringBuilder b = new StringBuilder();
        BvhWriter.appendValue(b, x, false, places);
        String s = b.toString();
        int point = s.indexOf('.');
        assertEquals(true, point < 0 || s.length() - point - 1 <= places, s);
        assertEquals(true, Math.abs(Double.parseDouble(s) - x) <= 0.5 * Math.pow(10, -places) * (1 + 1e-9), s);
    }

    /** {@code plain} is BigDecimal's positional text of the shortest decimal, trailing zeros and ".0" cut. */
    @Property(tries = 3000)
    void plainIsDoubleToStringsDigitsWithoutExponent(@ForAll long bits) {
        double x = Double.longBitsToDouble(bits);
        if (!Double.isFinite(x) || x == 0) {
            return;
        }
        String expected = new java.math.BigDecimal(Double.toString(x)).toPlainString();
        if (expected.indexOf('.') >= 0) {
            expected = expected.replaceAll("0+$", "").replaceAll("\\.$", "");
        }
        assertEquals(expected, BvhWriter.plain(x));
        assertEquals(x, Double.parseDouble(BvhWriter.plain(x)));
    }

    @Test
    void plainWritesPowersOfTenAndRowValuesWithoutExponent() {
        assertEquals("10000000000", BvhWriter.plain(1e10));
        assertEquals("0.00001", BvhWriter.plain(1e-5));
        assertEquals("-0.000012345", BvhWriter.plain(-1.2345e-5));
        assertEquals("12340000", BvhWriter.plain(1.234e7));
        assertEquals("-2.5", BvhWriter.plain(-2.5));
        assertEquals("7", BvhWriter.plain(7.0));
        assertEquals("-0", BvhWriter.plain(-0.0));
        for (int k = -30; k <= 30; k++) {
            double x = Math.pow(10, k) * 1.75;
            assertEquals(x, Double.parseDouble(BvhWriter.plain(x)), BvhWriter.plain(x));
            assertTrue(BvhWriter.plain(x).indexOf('E') < 0, BvhWriter.plain(x));
        }
    }
}
