"""Figure conventions: caption wrapping by display width (Japanese counts double)."""

from servorepro.figures import display_width, wrap


def test_display_width_counts_full_width_characters_twice():
    assert display_width("図1 Fig") == 2 + 1 + 1 + 3


def test_wrap_respects_display_width_and_keeps_every_character():
    text = "第1.8図 クーロン摩擦を持つ二次系サーボ機構の周波数応答特性 — Frequency response"
    lines = wrap(text, 30)
    assert all(display_width(line) <= 30 for line in lines)
    assert "".join(lines).replace(" ", "") == text.replace(" ", "")
    assert len(lines) >= 3
