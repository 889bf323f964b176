package io.github.iksolver.viewer;

import java.nio.charset.StandardCharsets;
import java.util.HashMap;
import java.util.Map;

/**
 * The diffuse colours ({@code Kd}) of the materials in Wavefront MTL files. Everything else an MTL
 * file says is accepted and ignored, and so is a line that cannot be read: a material that is
 * missing or has no readable colour is drawn in the default colour.
 */
final class MaterialLibrary {
    private final Map<String, float[]> diffuse = new HashMap<>();

    void read(byte[] mtl) {
        String current = null;
        for (String raw : new String(mtl, StandardCharsets.UTF_8).split("\r\n|\r|\n")) {
            int hash = raw.indexOf('#');
            String line = (hash >= 0 ? raw.substring(0, hash) : raw).trim();
            if (line.startsWith("newmtl")) {
                current = line.substring("newmtl".length()).trim();
            } else if (current != null && (line.startsWith("Kd ") || line.startsWith("Kd\t"))) {
                float[] colour = colour(line.substring(2).trim().split("\\s+"));
                if (colour != null) {
                    diffuse.put(current, colour);
                }
            }
        }
    }

    /** Gives a material its diffuse colour (red, green, blue), as a format other than MTL read it. */
    void put(String material, float[] colour) {
        diffuse.put(material, colour.clone());
    }

    private static float[] colour(String[] parts) {
        try {
            float r = Float.parseFloat(parts[0]);
            float g = parts.length >= 3 ? Float.parseFloat(parts[1]) : r;
            float b = parts.length >= 3 ? Float.parseFloat(parts[2]) : r;
            if (!Float.isFinite(r) || !Float.isFinite(g) || !Float.isFinite(b)) {
                return null;
            }
            return new float[] {r, g, b};
        } catch (NumberFormatException e) {
            return null;
        }
    }

    /** @return the material's diffuse colour, or {@code fallback} */
    float[] diffuse(String material, float[] fallback) {
        return diffuse.getOrDefault(material, fallback);
    }
}
