# A misspelt key (max_hypothesis): the component must refuse to start and name it.
filter:
  max_hypothesis: 3
