"""The ``eval`` command: the paper's Sec. IV study run with the product's own engine.

Simulated users answer the dialogue for every scenario x method x explanation x trial;
``statistics`` runs the ANOVA and Tukey HSD, ``report`` writes Markdown and the Fig. 4/5
style plots, ``results`` holds the tables and their JSON form.
"""
