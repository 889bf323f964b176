package io.github.iksolver.viewer.collada;

import io.github.iksolver.engine.xml.XmlTree;

import java.util.HashMap;
import java.util.Map;

/**
 * The colour of each material: {@code <material>} → {@code instance_effect} → {@code <effect>} →
 * {@code profile_COMMON} → its technique's {@code <phong>}, {@code <lambert>}, {@code <blinn>}
 * ({@code diffuse}) or {@code <constant>} ({@code emission}) colour. A texture gives a neutral
 * colour, said once; a material without a colour is drawn in the default one.
 */
final class Materials {
    /** What a textured material is drawn in: the image is not read. */
    static final float[] NEUTRAL = {0.7f, 0.7f, 0.7f};
    private static final String[] SHADINGS = {"phong", "lambert", "blinn", "constant"};

    private final ColladaDocument document;
    /** Colour by material element; null for none. */
    private final Map<Integer, float[]> colours = new HashMap<>();

    Materials(ColladaDocument document) {
        this.document = document;
    }

    /** @return the material's colour (red, green, blue in [0, 1]), or null for none */
    float[] colour(int material) throws ColladaException {
        if (!colours.containsKey(material)) {
            colours.put(material, read(material));
        }
        return colours.get(material);
    }

    private float[] read(int material) throws ColladaException {
        XmlTree tree = document.tree;
        int instance = tree.child(material, "instance_effect");
        if (instance == XmlTree.NONE) {
            return null;
        }
        int effect = document.resolve(instance, "url", "effect");
        int technique = document.path(effect, "profile_COMMON", "technique");
        if (technique == XmlTree.NONE) {
            return null;
        }
        for (String shading : SHADINGS) {
            int model = tree.child(technique, shading);
            if (model == XmlTree.NONE) {
                continue;
            }
            int colour = tree.child(model, shading.equals("constant") ? "emission" : "diffuse");
            if (colour == XmlTree.NONE) {
                return null;
            }
            int value = tree.child(colour, "color");
            if (value != XmlTree.NONE) {
                double[] rgb = document.doubles(value, 3);
                return new float[] {unit(rgb[0]), unit(rgb[1]), unit(rgb[2])};
            }
            if (tree.child(colour, "texture") != XmlTree.NONE) {
                document.warnOnce(ColladaWarning.Kind.TEXTURE, colour, "materials coloured by a texture are drawn "
                        + "in a neutral grey (images are not read)");
                return NEUTRAL;
            }
            return null;
        }
        return null;
    }

    private static float unit(double value) {
        return Double.isFinite(value) ? (float) Math.max(0, Math.min(1, value)) : 0;
    }
}
