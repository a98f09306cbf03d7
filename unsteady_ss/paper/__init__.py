"""The reproduction of Wells & Queijo (1978): data, experiment, figures, main job.

Modules
-------
reference_data  published reference data with sources (Jones 1940, Tables 1-2)
experiment      the paper's estimation experiment (Tables 1 and 2), Monte Carlo
figures         data behind the paper's figures
gust_figures    data behind the gust figures and results.json["gust"]
gust_loads      the Navion under the gust rules (CS-23, the CS-25 tuned gust)
lateral         the Navion's lateral modes beside Nelson's published roots
frequency_domain  the Navion in the frequency domain: equivalent systems, estimates, input design
filter_error    output error against filter error in turbulence (Monte-Carlo)
identifiability  whether flight data identify the unsteady model's own lag constants
plotting        plots of the data of figures
gust_plotting   plots of the gust records of gust_figures
estimation_plotting  plots of output-error estimates: fits per manoeuvre, convergence
results         results.json: its records, its schema and its writer
reproduce       the main job: every figure, table and results.json
"""
