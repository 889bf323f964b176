package io.github.iksolver.viewer.app;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.List;

/**
 * The heads-up display: lines of text in the bottom-left corner on a dark, translucent backing
 * panel with a thin border, so that they read over any part of the scene. Drawn the same way in
 * the window and into images ({@code --hud}).
 */
public final class Hud {
    static final Color PANEL = new Color(0, 0, 0, 190);
    static final Color BORDER = new Color(0x60, 0x60, 0x60);
    static final Color TEXT = new Color(0xE0, 0xE0, 0xE0);
    static final int MARGIN = 10;
    static final int PADDING = 8;
    private static final Font FONT = new Font(Font.MONOSPACED, Font.PLAIN, 13);

    private Hud() {
    }

    /** Draws {@code lines} onto {@code g}, whose drawing area is {@code height} pixels high. */
    static void draw(Graphics2D g, List<String> lines, int height) {
        Graphics2D hud = (Graphics2D) g.create();
        try {
            hud.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            hud.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            hud.setFont(FONT);
            FontMetrics metrics = hud.getFontMetrics();
            int lineHeight = metrics.getHeight();
            int textWidth = 0;
            for (String line : lines) {
                textWidth = Math.max(textWidth, metrics.stringWidth(line));
            }
            int panelWidth = textWidth + 2 * PADDING;
            int panelHeight = lines.size() * lineHeight + 2 * PADDING;
            int top = height - MARGIN - panelHeight;
            hud.setColor(PANEL);
            hud.fillRoundRect(MARGIN, top, panelWidth, panelHeight, 8, 8);
            hud.setColor(BORDER);
            hud.setStroke(new BasicStroke(1));
            hud.drawRoundRect(MARGIN, top, panelWidth, panelHeight, 8, 8);
            hud.setColor(TEXT);
            for (int i = 0; i < lines.size(); i++) {
                hud.drawString(lines.get(i), MARGIN + PADDING, top + PADDING + metrics.getAscent() + i * lineHeight);
            }
        } finally {
            hud.dispose();
        }
    }

    /** A copy of {@code image} with the lines drawn on it. */
    static BufferedImage onto(BufferedImage image, List<String> lines) {
        BufferedImage copy = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = copy.createGraphics();
        try {
            g.drawImage(image, 0, 0, null);
            draw(g, lines, image.getHeight());
        } finally {
            g.dispose();
        }
        return copy;
    }
}
