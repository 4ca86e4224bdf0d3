# examples: written below
