package org.retarget.analysis.plot;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/** A page of {@code retarget view} read back without a browser: its data and each clip's packed channels. */
public record ViewerPages(String html, JsonNode data, List<byte[]> clipBytes) {
    private static final Pattern DATA = Pattern.compile(
            "<script type=\"application/json\" id=\"viewer-data\">(.*?)</script>", Pattern.DOTALL);
    private static final Pattern CLIP = Pattern.compile(
            "<script type=\"application/octet-stream\" id=\"clip-data-(\\d+)\">([A-Za-z0-9+/=]*)</script>");

    /** Reads the page's data and clip blocks (the clip blocks in order 0, 1, ...). */
    public static ViewerPages parse(String html) {
        Matcher d = DATA.matcher(html);
        if (!d.find()) {
            throw new IllegalArgumentException("no viewer-data script in the page");
        }
        JsonNode data;
        try {
            data = new ObjectMapper().readTree(d.group(1));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        List<byte[]> clips = new ArrayList<>();
        Matcher c = CLIP.matcher(html);
        while (c.find()) {
            if (Integer.parseInt(c.group(1)) != clips.size()) {
                throw new IllegalArgumentException("clip block " + c.group(1) + " out of order");
            }
            clips.add(Base64.getDecoder().decode(c.group(2)));
        }
        return new ViewerPages(html, data, clips);
    }

    /** The channel values of clip {@code i} as the page decodes them, row after row. */
    public double[] values(int i) {
        JsonNode clip = data.get("clips").get(i);
        int channels = clip.get("decimals").size();
        int[] decimals = new int[channels];
        boolean[] rotation = new boolean[channels];
        for (int c = 0; c < channels; c++) {
            decimals[c] = clip.get("decimals").get(c).asInt();
            rotation[c] = clip.get("channelKinds").get(c).asInt() >= 3;
        }
        return PackedChannels.decode(clipBytes.get(i), clip.get("frames").asInt(), decimals, rotation);
    }
}
