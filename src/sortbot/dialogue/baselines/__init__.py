"""The paper's two baselines (Section V), behind the same session interface as the proposed
mechanism: ``greet()`` and ``step(utterance) -> Reply``."""
