"""One reader per kind of page markup; ``app.importer.extract`` chooses among them."""
