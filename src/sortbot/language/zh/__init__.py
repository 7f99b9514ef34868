"""The Chinese language layer (jieba + HIT Tongyici Cilin)."""

from sortbot.language.zh.language import ChineseLanguage

__all__ = ["ChineseLanguage"]
