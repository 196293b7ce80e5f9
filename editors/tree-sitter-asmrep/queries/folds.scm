; A section, a definition's body or a preset's overrides.
(block) @fold
