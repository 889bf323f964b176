package io.github.iksolver.ik;

/**
 * Something that can be drawn for a bone, such as the viewer's {@code Mesh}. The library only
 * carries it; a {@link ChainView} decides how to draw it. This keeps the library free of any
 * graphics code.
 */
public interface BoneShape {
}
