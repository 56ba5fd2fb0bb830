# Shader embedding
