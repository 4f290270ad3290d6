"""semkin: zero-shot, language-guided robot manipulation.

Pipeline: perception (Set-of-Mark) -> semantics (task instance) -> tasks/motion (MTC-style
planning) -> execution. See shared DESIGN.md for the map.
"""

__version__ = "0.1.0"
